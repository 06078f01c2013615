"""The Python module fishsim (python/src, docs/python.md), run by CTest (python_tests) with
PYTHONPATH at the built module, FISHSIM_EXE the fishsim program and FISH_SOURCE_DIR the tree."""

import json
import os
import subprocess
import threading

import numpy as np
import pytest

import fishsim

ROOT = os.environ.get("FISH_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CRUISE = os.path.join(ROOT, "config", "scenarios", "lighthill_cruise.yaml")
TURN = os.path.join(ROOT, "config", "scenarios", "lighthill_turn_left.yaml")
SCHOOL = os.path.join(ROOT, "config", "scenarios", "lighthill_school.yaml")
FISH = os.path.join(ROOT, "config", "fish", "tu_lighthill.yaml")
SHORT = {"simulation.duration": 0.5}


def test_run_returns_the_summary_and_the_trajectory_of_the_files(tmp_path):
    r = fishsim.run(CRUISE, SHORT, out=tmp_path)
    assert r.exit_code == 0 and r.complete
    assert r.out == str(tmp_path)
    with open(tmp_path / "summary.json") as f:
        written = json.load(f)
    assert list(r.summary.keys()) == list(written.keys())
    assert r.summary["state_hash"] == written["state_hash"]
    with open(tmp_path / "trajectory.csv") as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    assert list(r.trajectory.keys()) == header
    t = r.trajectory["t"]
    assert t.dtype == np.float64 and len(t) == len(rows)
    np.testing.assert_array_equal(t, [float(row[0]) for row in rows])
    assert r.trajectory["action"][-1] == "swim"
    # Without out, nothing is kept and the result is the same.
    r2 = fishsim.run(CRUISE, SHORT)
    assert r2.out is None
    assert r2.summary["state_hash"] == r.summary["state_hash"]
    np.testing.assert_array_equal(r2.trajectory["com_x"], r.trajectory["com_x"])


def test_overrides_are_the_command_lines_set():
    slow = fishsim.run(CRUISE, {"simulation.duration": 2, "schedule.0.speed": 0.3})
    fast = fishsim.run(CRUISE, ["simulation.duration=2", "schedule.0.speed=1.0"])
    assert fast.summary["distance_bl"] > slow.summary["distance_bl"]


def test_a_dict_scenario_runs_as_its_file_does():
    d = {
        "fish": FISH,
        "simulation": {"dt": 0.004, "duration": 0.5, "integrator": "implicit-midpoint"},
        "water": {"model": "lighthill", "viscosity": 0.02, "added_mass_beta": 0.5,
                  "density": 0, "current": [0, 0, 0]},
        "controller": {"phase_lag_deg": 110,
                       "swim_map": [[0, 0.8, 0], [0.3, 1.0, 1], [1, 3.0, 0.9]]},
        "schedule": [{"at": 0, "action": "swim", "speed": 0.6}],
        "fins": {"enabled": True},
        "output": {"every": 5},
    }
    assert fishsim.run(d).summary["state_hash"] == fishsim.run(CRUISE, SHORT).summary["state_hash"]


def test_errors_raise_config_error_with_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("base: %s\nsimulation: {dt: -1}\n" % CRUISE)
    with pytest.raises(fishsim.ConfigError) as e:
        fishsim.run(str(bad))
    message = str(e.value)
    assert message == "%s:2:18: simulation.dt (s) must be in (0, 10] (got -1)" % bad
    cli = subprocess.run([os.environ["FISHSIM_EXE"], "run", str(bad), "--out",
                          str(tmp_path / "out")], capture_output=True, text=True)
    assert cli.returncode == 2
    assert message in cli.stderr
    assert not (tmp_path / "out").exists()
    with pytest.raises(fishsim.ConfigError, match=r"^--set controller.phase_lag=90: unknown key"):
        fishsim.World(CRUISE, {"controller.phase_lag": 90})
    # A str where a number belongs is refused, as a quoted number in a file; a str word is a word.
    with pytest.raises(fishsim.ConfigError) as e:
        fishsim.World(CRUISE, {"simulation.duration": "20"})
    assert str(e.value) == ('--set simulation.duration="20": simulation.duration (s) must be a '
                            'number, not the quoted string "20" (write it without quotes)')
    assert fishsim.World(CRUISE, {"water.model": "tu", "simulation.duration": 20}).duration == 20
    assert issubclass(fishsim.ConfigError, ValueError)


def test_node_positions_and_velocities_are_views_updated_by_step():
    w = fishsim.World(CRUISE)
    p = w.positions(0)
    v = w.velocities(0)
    assert p.shape == (23, 3) and v.shape == (23, 3)
    assert not p.flags.writeable and not p.flags.owndata
    before = p.copy()
    w.step(25)
    assert w.steps == 25 and w.time == pytest.approx(0.1)
    assert not np.array_equal(p, before)  # the same array, moved by step
    assert np.shares_memory(p, w.positions(0))
    assert np.abs(v).max() > 0
    with pytest.raises(IndexError):
        w.positions(1)


def test_stepping_a_world_gives_the_runs_bits():
    w = fishsim.World(CRUISE, SHORT)
    w.step(round(0.5 / w.dt))
    assert w.state_hash == fishsim.run(CRUISE, SHORT).summary["state_hash"]


def test_save_and_restore_continue_bit_identically():
    w = fishsim.World(TURN)
    w.step(2000)
    saved = w.save()
    assert saved.steps == 2000
    w.step(1000)
    first = (w.state_hash, w.positions(0).copy())
    w.restore(saved)
    assert w.steps == 2000
    w.step(1000)
    assert w.state_hash == first[0]
    np.testing.assert_array_equal(w.positions(0), first[1])
    with pytest.raises(fishsim.ConfigError):
        fishsim.World(CRUISE).restore(saved)


def test_speed_and_turn_commands_steer_the_fish():
    slow, fast = fishsim.World(CRUISE), fishsim.World(CRUISE)
    # After the schedule's first entry (at 0 s) has started, or it would replace the command.
    slow.step(1)
    fast.step(1)
    slow.swim(0.3)
    fast.swim(1.0)
    slow.step(8000)
    fast.step(8000)
    assert fast.summary()["distance_bl"] > 1.3 * slow.summary()["distance_bl"]
    # lighthill_turn_left.yaml without its own turn (moved past the end), turned from Python instead.
    w = fishsim.World(TURN, {"schedule.1.at": 100})
    w.step(4000)
    w.turn(90, "right")
    w.step(16000)
    turns = w.summary()["turns"]
    assert len(turns) == 1 and turns[0]["commanded_deg"] == -90
    assert turns[0]["achieved_deg"] < -60
    with pytest.raises(ValueError):
        w.turn(90, "up")


def test_raw_activations_replace_the_controllers_command():
    w = fishsim.World(CRUISE)
    left = [0.0, 0.0, 0.8, 0.0, 0.8, 0.0]
    w.set_activations(left)
    w.step(200)
    assert w.activations() == left
    w.set_activations(None)
    w.step(200)
    assert w.activations() != left
    with pytest.raises(ValueError):
        w.set_activations([2.0] * 6)


def test_a_diverging_step_raises_simulation_error():
    w = fishsim.World(CRUISE, {"simulation.integrator": "semi-implicit", "simulation.dt": 0.004})
    with pytest.raises(fishsim.SimulationError, match=r"^fish 0: step \d+ \(t = "):
        w.step(20000)


def test_many_fish_and_threads_give_the_same_bits():
    a = fishsim.World(SCHOOL, {"school.count": 6})
    b = fishsim.World(SCHOOL, {"school.count": 6})
    assert a.size == len(a) == 6
    b.threads = 2
    a.step(200)
    b.step(200)
    assert a.state_hash == b.state_hash
    assert not np.array_equal(a.positions(0), a.positions(5))


def test_step_releases_the_gil_so_threads_run_worlds_in_parallel():
    counted = []
    stop = threading.Event()

    def count():
        n = 0
        while not stop.is_set():
            n += 1
            if n % 1000 == 0:
                counted.append(n)

    w = fishsim.World(CRUISE)
    t = threading.Thread(target=count)
    t.start()
    try:
        before = len(counted)
        w.step(40000)  # about 0.2 s
        during = len(counted) - before
    finally:
        stop.set()
        t.join()
    assert during > 10
    results = []
    worlds = [fishsim.World(CRUISE, SHORT) for _ in range(2)]
    threads = [threading.Thread(target=lambda x=x: (x.step(2000), results.append(x.state_hash)))
               for x in worlds]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert len(results) == 2 and results[0] == results[1]


def test_compare_agrees_with_itself_and_finds_the_first_divergence(tmp_path):
    fishsim.run(TURN, {"simulation.duration": 2.0}, out=tmp_path / "a")
    fishsim.run(TURN, {"simulation.duration": 2.0, "schedule.0.speed": 0.7}, out=tmp_path / "b")
    a, b = tmp_path / "a" / "trajectory.csv", tmp_path / "b" / "trajectory.csv"
    same = fishsim.compare(a, str(a))
    assert same["agree"] and same["message"] == ""
    assert same["rows"] > 10 and same["columns"]["com_x"]["mismatches"] == 0
    diff = fishsim.compare(a, b, columns=["com_x", "speed_bl_per_s"])
    assert not diff["agree"]
    assert sorted(diff["columns"]) == ["com_x", "speed_bl_per_s"]
    assert diff["message"].startswith("first divergence at t = ")
    # The CLI says the same and exits 1.
    cli = subprocess.run([os.environ["FISHSIM_EXE"], "compare", str(a), str(b), "--columns",
                          "com_x,speed_bl_per_s"], capture_output=True, text=True)
    assert cli.returncode == 1 and diff["message"] in cli.stdout + cli.stderr
    # A loose enough tolerance makes them agree; a missing file is bad input.
    assert fishsim.compare(a, b, rtol=0, atol=1e9)["agree"]
    with pytest.raises(fishsim.ConfigError) as e:
        fishsim.compare(a, tmp_path / "none.csv")
    assert str(e.value) == str(tmp_path / "none.csv") + ": cannot read the file"


def test_render_draws_what_the_cli_draws(tmp_path):
    picture = fishsim.render(CRUISE, SHORT, time=0.25, size=(160, 90), png=tmp_path / "py.png")
    assert picture.shape == (90, 160, 3) and picture.dtype == np.uint8
    # The fish is drawn: the picture is not one colour, and it differs from the empty floor's.
    assert len(np.unique(picture.reshape(-1, 3), axis=0)) > 50
    subprocess.run([os.environ["FISHSIM_EXE"], "render", CRUISE, "--set",
                    "simulation.duration=0.5", "--time", "0.25", "--size", "160x90", "--png",
                    str(tmp_path / "cli.png"), "--quiet"], check=True)
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    # Later in the swim the picture changes; drawing twice in one process works.
    later = fishsim.render(CRUISE, SHORT, time=0.5, size=(160, 90), view="top")
    assert later.shape == picture.shape and not np.array_equal(later, picture)


def test_render_refuses_bad_arguments():
    with pytest.raises(fishsim.ConfigError, match="view 'under' must be side, top, front or follow"):
        fishsim.render(CRUISE, SHORT, view="under")
    with pytest.raises(fishsim.ConfigError, match="outside the scenario"):
        fishsim.render(CRUISE, SHORT, time=2.0)
    with pytest.raises(fishsim.ConfigError, match="must be within 16-8192 pixels"):
        fishsim.render(CRUISE, SHORT, size=(100000, 100000))


def write_tune_file(folder):
    path = folder / "t.yaml"
    path.write_text(
        f"scenario: {CRUISE}\n"
        "set: [simulation.duration=1.0, schedule.0.speed=1.0]\n"
        "parameters:\n"
        "  - {path: controller.phase_lag_deg, min: 30, max: 180}\n"
        "objective:\n"
        "  - {maximize: mean_speed_bl_per_s}\n"
        "optimizer: {method: cmaes, sigma0: 0.3}\n"
        "budget: 6\n")
    return path


def test_tune_runs_the_search_the_cli_runs(tmp_path):
    tune_file = write_tune_file(tmp_path)
    r = fishsim.tune(tune_file, out=tmp_path / "py", threads=2)
    report = r["report"]
    assert 2 <= report["evaluations"] <= 6 and len(report["history"]) >= 1
    rows = (tmp_path / "py" / "evaluations.csv").read_text().strip().splitlines()
    assert len(rows) == 1 + report["evaluations"]
    assert report["best_objective"] <= report["initial_objective"]
    subprocess.run([os.environ["FISHSIM_EXE"], "tune", str(tune_file), "--out",
                    str(tmp_path / "cli"), "--threads", "1", "--quiet"], check=True,
                   stdout=subprocess.DEVNULL)
    # The same trials, bit for bit, whatever the thread count.
    for name in ["evaluations.csv", "tuned.yaml"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    assert r["tuned_yaml"] == (tmp_path / "cli" / "tuned.yaml").read_text()
    # The tuned scenario runs and gives the best trial's speed.
    best = fishsim.run(tmp_path / "py" / "tuned.yaml")
    assert best.summary["mean_speed_bl_per_s"] == pytest.approx(
        report["best_figures"]["mean_speed_bl_per_s"], rel=0, abs=0)


def test_tune_refuses_a_bad_tune_file_with_the_clis_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"scenario: {CRUISE}\nparameters: []\nobjective: []\nbudgett: 3\n")
    cli = subprocess.run([os.environ["FISHSIM_EXE"], "tune", str(bad)], capture_output=True,
                         text=True)
    assert cli.returncode == 2
    with pytest.raises(fishsim.ConfigError) as e:
        fishsim.tune(bad)
    assert str(e.value) == cli.stderr.strip()
    with pytest.raises(fishsim.ConfigError, match="budget 1 must be in"):
        fishsim.tune(write_tune_file(tmp_path), budget=1)
