"""The Python module against the command line: same files, same numbers to the last digit, same messages; the
external solver's rows as the harness's own evaluation of its files, lies included. Run by CTest (tests/CMakeLists.txt)
with SURVPLAN_CLI (the survplan binary) and SURVPLAN_SOURCE (the source tree) set and the module on PYTHONPATH."""
import csv
import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import survplan

CLI = os.environ["SURVPLAN_CLI"]
SOURCE = os.environ["SURVPLAN_SOURCE"]
PAPER22 = os.path.join(SOURCE, "instances", "paper22-2d.txt")
PLANNER = os.path.join(SOURCE, "examples", "catmull_rom_planner.py")


def run(*args, check=True):
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=120)
    if check and r.returncode != 0:
        raise AssertionError(f"{args}: exit {r.returncode}\n{r.stdout}{r.stderr}")
    return r


def cli_error(*args):
    r = run(*args, check=False)
    assert r.returncode == 2, r.stdout + r.stderr
    prefix = "survplan: error: "
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith(prefix), line
    return line[len(prefix):]


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_instances_round_trip(tmp_path):
    a = survplan.read_instance(PAPER22)
    assert len(a) == 22 and a.planar and a.name == "paper22-2d"
    assert a.positions.shape == (22, 3)
    a.write(str(tmp_path / "copy.txt"))
    b = survplan.read_instance(str(tmp_path / "copy.txt"))
    assert np.array_equal(a.positions, b.positions) and a.radii == b.radii
    made = survplan.Instance([[0, 0, 0], [3, 4, 5]], radii=[None, 1.5], name="tiny")
    assert made.radii == [None, 1.5] and made.positions[1].tolist() == [3.0, 4.0, 5.0] and not made.planar
    cetsp = survplan.read_instance(os.path.join(SOURCE, "instances", "cetsp", "concentricCircles1.txt"))
    assert len(cetsp) == 17 and cetsp.radii[0] == 0.0 and cetsp.depot.tolist() == [100.0, 100.0, 0.0]
    tsplib = survplan.read_instance(os.path.join(SOURCE, "tests", "data", "berlin52.tsp"))
    assert len(tsplib) == 52


def test_solutions_round_trip(tmp_path):
    s = survplan.solve(PAPER22, delta=2.5, seed=2)
    s.write(str(tmp_path / "s.json"))
    r = survplan.read_solution(str(tmp_path / "s.json"))
    assert (r.solver, r.delta, r.seed, r.sequence) == (s.solver, s.delta, s.seed, s.sequence)
    assert r.tte_s == s.tte_s and r.length_m == s.length_m and r.path.length == s.path.length
    assert np.array_equal(r.waypoints, s.waypoints)
    assert r.parameters == s.parameters and r.parameters["epochs"] == 100
    assert r.stats is None and r.feasible is None and s.feasible is True


@pytest.mark.parametrize("solver,delta,seed,params", [("som-bezier", 2.5, 3, {}), ("som-bezier", 0, 1, {"epochs": 40}),
                                                       ("aa", 5, 1, {"rho": 5}), ("lio", 2.5, 4, {"rho": 2.5})])
def test_solve_agrees_with_the_command_line(tmp_path, solver, delta, seed, params):
    out = tmp_path / "cli.json"
    run("solve", PAPER22, "--solver", solver, "--delta", delta, "--seed", seed, "--out", out,
        *[f"--param={k}={v}" for k, v in params.items()])
    cli = json.loads(out.read_text())
    py = survplan.solve(PAPER22, solver, delta=delta, seed=seed, params=params)
    assert py.feasible
    assert py.tte_s == cli["tte_s"] and py.length_m == cli["length_m"]
    assert py.energy_wh == cli["energy_wh"] and py.energy_wh > 0
    assert py.sequence == cli["sequence"]
    assert py.waypoints.tolist() == cli["waypoints"]
    assert py.parameters == cli["parameters"]


def test_evaluate_agrees_with_the_command_line(tmp_path):
    s = survplan.solve(PAPER22, delta=2.5, seed=5)
    s.write(str(tmp_path / "s.json"))
    run("evaluate", tmp_path / "s.json", "--out", tmp_path / "e.json", "--trajectory", tmp_path / "t.csv", "--dt", 0.05)
    cli = json.loads((tmp_path / "e.json").read_text())
    e = survplan.evaluate(survplan.read_solution(str(tmp_path / "s.json")), dt=0.05)
    assert e.tte_s == cli["tte_s"] == s.tte_s and e.length_m == cli["length_m"]
    # The same energy as solve() gave, from the same profile.
    assert cli["energy_wh"] == pytest.approx(s.energy_wh, rel=1e-12)
    assert survplan.read_solution(str(tmp_path / "s.json")).evaluated().energy_wh == pytest.approx(s.energy_wh, rel=1e-9)
    table = np.loadtxt(tmp_path / "t.csv", delimiter=",", skiprows=1)
    assert table.shape == (len(e.t), 10)
    assert e.t[-1] == pytest.approx(e.tte_s, abs=1e-12)
    # The CSV holds 12 significant digits.
    np.testing.assert_allclose(table[:, 0], e.t, rtol=1e-11, atol=1e-9)
    np.testing.assert_allclose(table[:, 1:4], e.position, rtol=1e-11, atol=1e-9)
    np.testing.assert_allclose(table[:, 4:7], e.velocity, rtol=1e-11, atol=1e-9)
    np.testing.assert_allclose(table[:, 7:10], e.acceleration, rtol=1e-11, atol=1e-9)
    # Within the limits, at rest at both ends.
    assert np.abs(e.velocity[[0, -1]]).max() < 1e-9
    assert np.linalg.norm(e.velocity[:, :2], axis=1).max() <= 5.0 * 1.01


def test_errors_are_value_errors_with_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("0 0 0\n1 x 0\n")
    with pytest.raises(ValueError) as e:
        survplan.read_instance(str(bad))
    assert str(e.value) == cli_error("solve", bad)
    assert isinstance(e.value, survplan.InputError)
    with pytest.raises(ValueError) as e:
        survplan.solve(PAPER22, "aa", params={"rho": -1})
    assert str(e.value) == cli_error("solve", PAPER22, "--solver", "aa", "--rho", "-1")
    with pytest.raises(ValueError) as e:
        survplan.solve(PAPER22, "dijkstra")
    assert "unknown solver 'dijkstra'" in str(e.value)
    with pytest.raises(ValueError, match="epochs"):
        survplan.solve(PAPER22, params={"epochs": "many"})
    with pytest.raises(ValueError, match="delta"):
        survplan.solve(PAPER22, delta=float("nan"))
    with pytest.raises(ValueError, match="not finite"):
        survplan.Instance([[0, 0], [float("inf"), 1]])
    with pytest.raises(ValueError, match="shape"):
        survplan.Instance([1, 2, 3])
    with pytest.raises(ValueError, match="positive"):
        survplan.Limits(v_horiz=0)


def test_the_registry_and_its_typed_parameters():
    assert survplan.solvers() == ["som-bezier", "aa", "lio", "som-dubins", "memetic", "stop-and-go", "cetsp", "refine",
                                  "order-search"]
    epochs = {p.name: p for p in survplan.parameters("som-bezier")}["epochs"]
    assert epochs.type == "integer" and epochs.default == "100" and "[" in epochs.range
    assert "Parameter('rho', real" in repr(survplan.parameters("aa")[0])


def test_verify_lists_the_violations():
    inst = survplan.read_instance(PAPER22)
    path = survplan.Path()
    d, far = inst.depot, inst.positions[5]
    path.add_line(d, far)
    path.add_line(far, d)
    own = survplan.Solution(path, delta=2.5).evaluated()
    violations = survplan.verify(inst, own)
    assert any(v.startswith("location 1 ") for v in violations)
    assert not any(v.startswith("location 5 ") for v in violations)
    good = survplan.solve(inst, delta=2.5, seed=1)
    assert survplan.verify(inst, good) == []
    assert "TTE" in repr(good) and "feasible" in repr(good)


def test_restarts_keep_the_best_seed_on_any_number_of_threads():
    best = min((survplan.solve(PAPER22, delta=2.5, seed=s, params={"epochs": 20}) for s in (4, 5, 6)),
               key=lambda x: x.tte_s)
    for threads in (1, 2):
        r = survplan.solve(PAPER22, delta=2.5, seed=4, params={"epochs": 20}, restarts=3, threads=threads)
        assert r.tte_s == best.tte_s and r.seed == best.seed and r.feasible


def test_teams_agree_with_the_command_line(tmp_path):
    three = os.path.join(SOURCE, "instances", "paper22-2d-3depots.txt")
    run("solve", three, "--depots", "22,23,24", "--delta", 2.5, "--seed", 2, "--out", tmp_path / "team.json")
    cli = json.loads((tmp_path / "team.json").read_text())
    py = survplan.solve_team(three, depots=[22, 23, 24], delta=2.5, seed=2)
    assert py.feasible and cli["format"] == "survplan-solution/2"
    assert py.tte_s == cli["tte_s"] and py.total_tte_s == cli["total_tte_s"]
    assert [v.sequence for v in py.vehicles] == [v["sequence"] for v in cli["vehicles"]]
    assert py.tte_s == max(v.tte_s for v in py.vehicles)
    back = survplan.read_team_solution(str(tmp_path / "team.json"))
    assert back.tte_s == py.tte_s and survplan.verify_team(three, back) == []
    assert len(back.vehicles) == 3 and back.depots == [22, 23, 24] and "mission time" in repr(py)
    with pytest.raises(ValueError, match="one of them"):
        survplan.solve_team(three, vehicles=2, depots=[22])
    with pytest.raises(ValueError, match="not an objective"):
        survplan.solve_team(three, vehicles=2, objective="fastest")


def test_solve_releases_the_gil():
    # While a solve runs in another thread, this thread keeps running Python: no long gap between its steps.
    # Four solves (0.1-0.2 s each on this project's machine), so that the worker runs for a while.
    worker = threading.Thread(target=lambda: [survplan.solve(PAPER22, delta=2.5, seed=s) for s in range(1, 5)])
    stamps = [time.perf_counter()]
    worker.start()
    while worker.is_alive():
        stamps.append(time.perf_counter())
    assert stamps[-1] - stamps[0] > 0.2  # the solve took a while
    assert max(np.diff(stamps)) < 0.1


def test_no_folder_for_temporary_files_is_bad_input_not_a_bug(monkeypatch):
    # issue #24, finding 8: TMPDIR naming no folder was "internal error", exit 3
    monkeypatch.setenv("TMPDIR", "/nonexistent")
    with pytest.raises(ValueError, match="no folder for temporary files"):
        survplan.solve(PAPER22, "external", command=["/bin/true"])


def test_the_example_planner_and_its_five_line_version(tmp_path):
    s = survplan.solve(PAPER22, "external", delta=2.5, seed=1,
                       command=["/usr/bin/python3", PLANNER, "{instance}", "{out}", "--delta", "{delta}"])
    assert s.feasible, s.stats.message
    assert s.tte_s == pytest.approx(64.396, abs=1e-3)  # docs/python.md
    five = tmp_path / "five.py"
    five.write_text(f"import sys; sys.path.insert(0, {os.path.dirname(survplan.__file__)!r})\n"
                    "import survplan\n"
                    "inst, out = survplan.read_instance(sys.argv[1]), sys.argv[2]\n"
                    "order = survplan.etsp_order(inst.positions)\n"
                    "path = survplan.catmull_rom_tour(inst.positions[order])\n"
                    "survplan.Solution(path, sequence=order).write(out)\n")
    five_lines = survplan.solve(PAPER22, "external", command=["/usr/bin/python3", str(five), "{instance}", "{out}"])
    assert five_lines.feasible and five_lines.tte_s > 0


LIAR = """import json, sys
src, out, mode = sys.argv[1], sys.argv[2], sys.argv[3]
s = json.load(open(src))
s["tte_s"] = 1.0
s["length_m"] = 1.0
if mode == "miss":  # the first leg out as a line, and straight back: most locations are missed
    a, b = s["path"][0]["control_points"][0], s["path"][0]["control_points"][3]
    s["path"] = [{"kind": "line", "from": a, "to": b}, {"kind": "line", "from": b, "to": a}]
    s["sequence"], s["waypoints"] = [], []
json.dump(s, open(out, "w"))
"""


def sweep_rows(tmp_path, solvers, trials=2, delta=(2.5,), timeout=None):
    experiment = {"name": "py", "trials": trials, "instances": [PAPER22], "grid": {"delta": list(delta)},
                  "solvers": solvers}
    if timeout:
        experiment["trial_timeout_s"] = timeout
    (tmp_path / "e.json").write_text(json.dumps(experiment))
    out = tmp_path / "r.csv"
    run_result = run("sweep", tmp_path / "e.json", "--out", out, check=False)
    assert run_result.returncode in (0, 1), run_result.stderr
    return {(r["config"], r["trial"]): r for r in read_rows(out)}


def test_an_external_solvers_row_is_the_harness_evaluation_of_its_file(tmp_path):
    planner = ["/usr/bin/python3", PLANNER, "{instance}", "{out}", "--delta", "{delta}", "--seed", "{seed}"]
    rows = sweep_rows(tmp_path, [{"solver": "external", "config": "cr", "command": planner, "keep_solutions": True}])
    row = rows[("cr", "1")]
    assert row["status"] == "ok" and row["feasible"] == "true" and row["solver"] == "external"
    kept = tmp_path / row["solution_file"]
    run("evaluate", kept, "--out", tmp_path / "again.json")
    again = json.loads((tmp_path / "again.json").read_text())
    assert float(row["tte_s"]) == again["tte_s"] and float(row["length_m"]) == again["length_m"]
    assert run("verify", PAPER22, kept).returncode == 0


def test_a_lying_external_solver_is_recorded_with_the_true_tte_and_as_infeasible(tmp_path):
    honest = survplan.solve(PAPER22, delta=2.5, seed=1)
    honest.write(str(tmp_path / "honest.json"))
    (tmp_path / "liar.py").write_text(LIAR)
    liar = ["/usr/bin/python3", str(tmp_path / "liar.py"), str(tmp_path / "honest.json"), "{out}"]
    rows = sweep_rows(tmp_path, [{"solver": "external", "config": "fast", "command": liar + ["fast"]},
                                 {"solver": "external", "config": "miss", "command": liar + ["miss"]},
                                 {"solver": "external", "config": "slow", "command": ["sleep", "30"],
                                  "time_limit_s": 1}], trials=1)
    fast = rows[("fast", "1")]
    assert fast["feasible"] == "true" and float(fast["tte_s"]) == honest.tte_s  # its claimed 1 s is not believed
    miss = rows[("miss", "1")]
    assert miss["status"] == "infeasible" and miss["feasible"] == "false"
    assert float(miss["tte_s"]) > 1.0 and "beyond its radius" in miss["message"]
    slow = rows[("slow", "1")]
    assert slow["feasible"] == "false" and "killed" in slow["message"] and float(slow["wall_s"]) < 3.0


def test_bad_external_commands_are_refused_before_anything_runs(tmp_path):
    (tmp_path / "e.json").write_text(json.dumps({"name": "x", "trials": 1, "instances": [PAPER22], "grid": {"delta": [0]},
                                                 "solvers": [{"solver": "external", "command": ["p", "{nope}"]}]}))
    assert "unknown placeholder '{nope}'" in cli_error("sweep", tmp_path / "e.json", "--out", tmp_path / "r.csv")
    (tmp_path / "e.json").write_text(json.dumps({"name": "x", "trials": 1, "instances": [PAPER22], "grid": {"delta": [0]},
                                                 "solvers": [{"solver": "external"}]}))
    assert "needs [program, arguments...]" in cli_error("sweep", tmp_path / "e.json", "--out", tmp_path / "r.csv")
    (tmp_path / "e.json").write_text(json.dumps({"name": "x", "trials": 1, "instances": [PAPER22], "grid": {"delta": [0]},
                                                 "solvers": [{"solver": "aa", "command": ["p"]}]}))
    assert "only the external solver" in cli_error("sweep", tmp_path / "e.json", "--out", tmp_path / "r.csv")
    assert not (tmp_path / "r.csv").exists()


def test_bound_and_refine_agree_with_the_command_line():
    diamonds = os.path.join(SOURCE, "instances", "cetsp", "rotatingDiamonds1.txt")
    b = survplan.bound(survplan.read_instance(diamonds))
    assert b.proven
    assert abs(b.length_lb_m - 32.389) < 1e-3 and b.length_lb_m <= b.length_ub_m
    out = run("bound", diamonds).stdout
    assert f"lower bound {b.length_lb_m:.6f} m" in out and f"TTE lower bound {b.tte_lb_s:.6f} s" in out
    paper = survplan.read_instance(PAPER22)
    som = survplan.solve(paper, "som-bezier", delta=5.0, seed=3)
    refined = survplan.refine(paper, som, rounds=1)
    assert refined.tte_s < som.tte_s and survplan.verify(paper, refined) == []
    assert list(refined.sequence) == list(som.sequence)


def test_a_chain_refuses_what_would_poison_it():
    # A NaN, infinite or huge scale, or a coordinate beyond 1e6 m, used to make a chain every later step spun on.
    points = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    for scale in (float("nan"), float("inf"), 1e300):
        with pytest.raises(survplan.InputError, match="tangent scale"):
            survplan.catmull_rom_tour(points, scale)
    with pytest.raises(survplan.InputError, match="within"):
        survplan.catmull_rom_tour(np.array([[0.0, 0.0], [1e200, 0.0], [10.0, 10.0]]))


def test_solve_returns_its_trace_as_the_command_line_writes_it(tmp_path):
    py = survplan.solve(PAPER22, "som-bezier", delta=2.5, seed=3, trace=True)
    assert len(py.trace) > 5 and py.trace[-1][2] == py.tte_s
    assert all(b[2] < a[2] and b[0] >= a[0] for a, b in zip(py.trace, py.trace[1:]))
    assert survplan.solve(PAPER22, "som-bezier", delta=2.5, seed=3).trace == []
    run("solve", PAPER22, "--delta", 2.5, "--seed", 3, "--trace", tmp_path / "t.csv", "--out", tmp_path / "s.json")
    table = np.loadtxt(tmp_path / "t.csv", delimiter=",", skiprows=1, ndmin=2)
    assert table[:, 2].tolist() == [p[2] for p in py.trace]  # the same improvements, the CPU times aside
    assert table[-1, 2] == json.loads((tmp_path / "s.json").read_text())["tte_s"]
    with pytest.raises(ValueError, match="trace: the trace of one solve of one vehicle"):
        survplan.solve(PAPER22, delta=2.5, restarts=2, trace=True)
