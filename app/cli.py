"""The ``eyels`` command. Each subcommand lives in ``app/commands/<name>.py`` and exposes
``add_parser(subparsers)`` and ``run(args) -> int``."""

from __future__ import annotations

import argparse
import importlib
import sys

from app.errors import USER_ERRORS, UserError

# Subcommand modules, in the order ``eyels --help`` lists them.
COMMANDS = ["scene", "train-seg", "seg-eval", "seg-runtime", "feat-eval", "bench-perception", "serve", "render", "dataset", "bench-render", "autorun", "bench", "bench-pool", "faults-sweep"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="eyels", description="EyeLS: shadow-guided needle landing.")
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        module = importlib.import_module(f"app.commands.{name.replace('-', '_')}")
        p = module.add_parser(sub)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        seed = getattr(args, "seed", None)
        if isinstance(seed, int) and seed < 0:  # every seeded command: numpy refuses negative seeds
            raise UserError(f"--seed: {seed} (allowed: a whole number >= 0)")
        from app.perception.stages import stages_off

        stages_off()  # a wrong $EYELS_PERCEPTION_OFF is refused before anything starts or is written
        return int(args._run(args) or 0)
    except USER_ERRORS as e:
        print(f"eyels {args.command}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
