#!/usr/bin/env python3
"""summarise.py on a made-up run: the checker's verdict decides feasibility
(not the file's claim), missing and unreadable files count as not feasible,
the targets follow from known numbers, the SVGs are well-formed XML."""
import json
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))


def put(path, obj):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(obj if isinstance(obj, str) else json.dumps(obj))


def ocp_file(approach, status, cost, time, its):
    pts = [{"t": 0.1 * i, "x": 10.0 * i, "y": 0.0, "z": 10.0} for i in range(11)]
    return {"kind": "ocp_lgl", "approach": approach, "status": status, "iterations": its, "qp_iterations": 0,
            "solve_time_s": time, "final_time": 1.0, "cost": cost, "cost_eq3": cost, "defect_max": 1e-9, "points": pts}


def check(feasible, cost=None, ad=0.5, flown_min_h=None):
    c = {"verdict": "feasible" if feasible else "infeasible", "feasible": feasible,
         "flyability": {"mean_deviation": ad, "max_deviation": 2 * ad}}
    if flown_min_h is not None:
        c["flown"] = {"min_h": flown_min_h}
    if cost is not None:
        c["recomputed_cost_eq3"] = cost
    return c


class Summarise(unittest.TestCase):
    def test_made_up_run(self):
        with tempfile.TemporaryDirectory() as work:
            out, chk = os.path.join(work, "out"), os.path.join(work, "check")
            put(os.path.join(work, "scenarios", "seed_1.json"),
                {"obstacles": [{"center": [50, 0, 10], "semi_axes": [5, 5, 5], "exponents": [2, 2, 2]}]})
            for s in (1, 2, 3):  # approach 2 feasible everywhere
                put(f"{out}/a2_{s}.json", {"status": "feasible", "cost": 300.0, "iterations": 7,
                                           "solve_time_s": 0.02, "points": []})
                put(f"{chk}/a2_{s}.json", check(True, ad=0.3))
                put(f"{out}/eq3_{s}.json", {"cost_eq3": 110.0, "cost_eq3_piecewise": 111.0})
            # seed 1: everyone solves; C3 / best(C1, Ipopt) = 100.5 / 99.8
            put(f"{out}/a1_1.json", ocp_file("ocp_cold", "feasible", 100.0, 0.05, 10))
            put(f"{chk}/a1_1.json", check(True, 100.0, 0.6))
            put(f"{out}/a3_1.json", ocp_file("ocp_warm", "feasible", 100.5, 0.01, 5))
            put(f"{chk}/a3_1.json", check(True, 100.5, 0.5, flown_min_h=-0.2))  # flown into a body
            put(f"{out}/ipopt_cold_1.json", ocp_file("ipopt_cold", "feasible", 99.8, 1.0, 40))
            put(f"{chk}/ipopt_cold_1.json", check(True, 99.8))
            put(f"{out}/ipopt_warm_1.json", ocp_file("ipopt_warm", "feasible", 100.2, 0.5, 20))
            put(f"{chk}/ipopt_warm_1.json", check(True, 100.2))
            # seed 2: approach 3 wrote nothing; approach 1's file is not JSON
            put(f"{out}/a1_2.json", "{not json")
            # seed 3: approach 3 claims feasible, the checker says no
            put(f"{out}/a3_3.json", ocp_file("ocp_warm", "feasible", 50.0, 0.001, 2))
            put(f"{chk}/a3_3.json", check(False, 50.0))
            res = os.path.join(work, "res")
            os.makedirs(res)
            run = subprocess.run([sys.executable, os.path.join(HERE, "summarise.py"), work, "--seed", "1", "--count", "3",
                                  "--txt", f"{res}/s.txt", "--json", f"{res}/s.json", "--svg-dir", f"{res}/img"],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr)
            with open(f"{res}/s.json") as f:
                j = json.load(f)
            s = j["summary"]
            self.assertEqual(s["a2"]["checker_feasible"], 3)
            self.assertEqual(s["a3"]["claimed_feasible"], 2)
            self.assertEqual(s["a3"]["checker_feasible"], 1)
            self.assertEqual(s["a1"]["present"], 1)  # the broken file is no file
            self.assertEqual(s["a1"]["checker_feasible"], 1)
            self.assertEqual(s["a3"]["refuted"], 1)  # seed 3: claimed, not confirmed
            self.assertEqual(s["a1"]["refuted"], 0)
            self.assertEqual(s["a3"]["flown_enters"], 1)  # seed 1
            self.assertEqual(s["a1"]["flown_enters"], 0)
            self.assertAlmostEqual(s["a3"]["median_time_s"], 0.01)
            self.assertAlmostEqual(s["a2"]["median_cost"], 110.0)  # C2 is the LGL Eq. 3 cost, not J_G
            met = {t["target"].split(" (")[0].split(":")[0]: t for t in j["targets"]}
            by = lambda prefix: next(t for k, t in met.items() if k.startswith(prefix))
            self.assertFalse(by("approach 3 feasible wherever")["met"])
            self.assertIn("1 / 3", by("approach 3 feasible wherever")["value"])
            self.assertTrue(by("Ct3 < Ct1")["met"])
            self.assertTrue(by("It3 <= It1")["met"])
            self.assertTrue(by("C3 within 1 %")["met"])
            self.assertIn("1.0070", by("C3 within 1 %")["value"])
            self.assertTrue(by("Ad3 mean")["met"])
            self.assertTrue(by("approach 3 median time")["met"])
            with open(f"{res}/s.txt") as f:
                text = f.read()
            self.assertIn("[unmet] approach 3 feasible wherever approach 2 is", text)
            names = sorted(os.listdir(f"{res}/img"))
            self.assertEqual(names, ["ocp_compare_ad.svg", "ocp_compare_costs.svg", "ocp_compare_paths_side.svg",
                                     "ocp_compare_paths_top.svg", "ocp_compare_times.svg"])
            for n in names:
                root = ET.parse(f"{res}/img/{n}").getroot()
                self.assertTrue(root.tag.endswith("svg"))
            # the example is seed 1 (every approach feasible): its paths are drawn
            top = ET.parse(f"{res}/img/ocp_compare_paths_top.svg").getroot()
            self.assertEqual(len([e for e in top.iter() if e.tag.endswith("polyline")]), 4)  # a2 has no points

    def test_same_work_counted_apart(self):
        # seed 1: (3) repeats (1)'s work (a warm start that is the cold start up
        # to rounding) and is slower by noise; seed 2: (3) does less work and is
        # faster. Ct3 < Ct1 on 1 of 2; the same work on seed 1 only.
        with tempfile.TemporaryDirectory() as work:
            out, chk = os.path.join(work, "out"), os.path.join(work, "check")
            for s in (1, 2):
                put(os.path.join(work, "scenarios", f"seed_{s}.json"), {"obstacles": []})
                put(f"{out}/a2_{s}.json", {"status": "feasible", "cost": 3.0, "iterations": 1,
                                           "solve_time_s": 0.01, "points": []})
                put(f"{chk}/a2_{s}.json", check(True, ad=0.1))
            runs = {("a1", 1): (1.0, 0.300, 20, 300), ("a3", 1): (1.0 + 1e-13, 0.301, 20, 300),
                    ("a1", 2): (2.0, 0.400, 30, 450), ("a3", 2): (2.0, 0.200, 15, 220)}
            for (a, s), (cost, t, its, qp) in runs.items():
                f = ocp_file("ocp_cold" if a == "a1" else "ocp_warm", "feasible", cost, t, its)
                f["qp_iterations"] = qp
                put(f"{out}/{a}_{s}.json", f)
                put(f"{chk}/{a}_{s}.json", check(True, cost))
            res = os.path.join(work, "res.json")
            run = subprocess.run([sys.executable, os.path.join(HERE, "summarise.py"), work, "--seed", "1", "--count", "2",
                                  "--json", res], capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr)
            with open(res) as f:
                ct = next(t for t in json.load(f)["targets"] if t["target"].startswith("Ct3 < Ct1"))
            self.assertIn("50.0 % of 2", ct["value"])
            self.assertIn("on 1 (seeds 1)", ct["detail"])
            self.assertIn("of the other 1, Ct3 < Ct1 on 100.0 %, fewer QP iterations on 100.0 %", ct["detail"])

    def test_bad_arguments(self):
        run = subprocess.run([sys.executable, os.path.join(HERE, "summarise.py"), "/nonexistent/folder"],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 2)
        self.assertIn("not a folder", run.stderr)


if __name__ == "__main__":
    unittest.main()
