"""Start the EyeLS dashboard: ``python launch_app.py`` (http://127.0.0.1:8080).

``--headless --autorun [--seed N]`` runs the same session loop without a browser, prints the
outcome and exits 0 when the needle landed. ``--help`` lists every option.
"""

import sys

from app.ui.server import main

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
