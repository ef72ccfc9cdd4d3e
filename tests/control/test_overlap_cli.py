"""``eyels autorun`` on the diffcase preset: stop for the light, a scripted operator move, the automatic one."""

from pathlib import Path

from app.cli import main

DIFFCASE = str(Path(__file__).parents[2] / "static" / "scenarios" / "diffcase.json")


def test_autorun_diffcase_stops_then_lands_with_manual_or_auto_light(tmp_path, capsys):
    assert main(["autorun", "--scenario", DIFFCASE, "--controller", "paper"]) == 1
    assert "outcome failed (light_correction_needed)" in capsys.readouterr().out
    script = tmp_path / "light.txt"
    script.write_text("# the operator turns the light clockwise once the controller asks\nstep=9999,dh_deg=-12\n")
    assert main(["autorun", "--scenario", DIFFCASE, "--controller", "paper", "--parts", "all",
                 "--light-script", str(script)]) == 0
    out = capsys.readouterr().out
    assert "light move before step" in out and "outcome landed" in out
    assert main(["autorun", "--scenario", DIFFCASE, "--controller", "eyels+", "--auto-light"]) == 0
    out = capsys.readouterr().out
    assert "Automatic light correction: rotating the light" in out and "outcome landed" in out


def test_autorun_with_faults_reports_them(capsys):
    assert main(["autorun", "--seed", "2", "--controller", "eyels+", "--faults", "dropout=0.1,latency_frames=1",
                 "--max-steps", "60"]) in (0, 1)
    assert "faults dropout=0.1,latency_frames=1" in capsys.readouterr().out
