#!/usr/bin/env python3
"""scripts/fault_table on hand-made run folders: each row's figures come from the events
given here (a take-over with an end, a laser fault measured by its pose gap, a mission the
firmware ended, start-up states that do not count), and no runs is exit 2."""
import json
import pathlib
import subprocess
import sys
import tempfile
import unittest

TOOL = pathlib.Path(sys.argv.pop(1)) if len(sys.argv) > 1 else pathlib.Path("scripts/fault_table")


def status(t, mission, phase, slam):
    return {"kind": "firmware_status", "t_s": t, "mission": mission, "phase": phase, "slam": slam}


def counter(t, name, value, was):
    return {"kind": "firmware_fault", "t_s": t, "source": 2, "counter": name, "value": value, "was": was}


def write_run(root, name, entries, events, passed=True):
    d = root / name
    d.mkdir(parents=True)
    (d / "report.json").write_text(json.dumps({"passed": passed, "faults": {"entries": entries}}))
    (d / "events.jsonl").write_text("".join(json.dumps(e) + "\n" for e in events))


def run_tool(root):
    return subprocess.run([sys.executable, str(TOOL), str(root)], capture_output=True, text=True)


class FaultTable(unittest.TestCase):
    def test_rows_are_measured_from_the_events(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            write_run(root, "a_pilot", [{"t_s": 24.0, "target": "vehicle", "kind": "pilot_take_over",
                                         "injected": 1, "duration_s": 1.0}], [
                status(0.03, 0, 0, 3),  # start-up: SLAM not yet mapping, mission idle
                status(2.0, 1, 3, 1),
                {"kind": "fault_start", "t_s": 24.0, "fault": "pilot_take_over", "target": "vehicle"},
                {"kind": "fault_end", "t_s": 25.0, "fault": "pilot_take_over", "target": "vehicle"},
                status(25.02, 1, 6, 1),
                counter(25.03, "pilot_take_overs", 1, 0),
                counter(25.03, "pilot_manual_ds", 2, 0),
                counter(26.03, "pilot_manual_ds", 10, 2),
                status(26.52, 1, 2, 1),
                counter(60.0, "vehicle_yaw_jumps", 1, 0),  # long after: not this fault's
                {"kind": "run_end", "t_s": 90.0},
            ])
            write_run(root, "b_stuck", [{"t_s": 15.0, "target": "laser", "kind": "stuck_ranges", "injected": 40}], [
                {"kind": "fault_start", "t_s": 15.0, "fault": "stuck_ranges", "target": "laser"},
                status(16.0, 1, 2, 3),
                counter(16.03, "laser_frozen_scans", 5, 0),
                counter(23.03, "laser_frozen_scans", 40, 35),
                {"kind": "firmware_pose_gap", "t_s": 23.1, "from_s": 14.9, "gap_s": 8.2},
                status(24.0, 1, 3, 1),
                {"kind": "run_end", "t_s": 90.0},
            ])
            write_run(root, "c_battery", [{"t_s": 15.0, "target": "vehicle", "kind": "battery_sag", "injected": 1,
                                           "duration_s": 20.0}], [
                {"kind": "fault_start", "t_s": 15.0, "fault": "battery_sag", "target": "vehicle"},
                status(16.0, 1, 7, 1),
                counter(17.03, "battery_low", 1, 0),
                counter(19.03, "battery_critical", 1, 0),
                status(19.0, 3, 7, 1),
                {"kind": "fault_end", "t_s": 35.0, "fault": "battery_sag", "target": "vehicle"},
                status(36.0, 3, 2, 1),
                {"kind": "run_end", "t_s": 60.0},
            ])
            out = run_tool(root)
            self.assertEqual(out.returncode, 0, out.stderr)
            rows = [l for l in out.stdout.splitlines() if l.startswith("| ") and "---" not in l][1:]
            self.assertEqual(len(rows), 3, out.stdout)
            pilot, stuck, battery = rows
            self.assertIn("| 1 | pilot_manual_ds +10, pilot_take_overs +1 (first after 1.0 s) | yes |", pilot)
            self.assertIn("2.5 s from start, 1.5 s after end", pilot)
            self.assertNotIn("vehicle_yaw_jumps", pilot)
            self.assertIn("| 40 | laser_frozen_scans +40 (first after 1.0 s) | yes | 9.0 s from start |", stuck)
            self.assertIn("battery_critical +1, battery_low +1 (first after 2.0 s)", battery)
            self.assertIn("no: mission ended on purpose (holds)", battery)

    def test_a_fault_never_recovered_and_a_failed_run_say_so(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            write_run(root, "lost", [{"t_s": 10.0, "target": "laser", "kind": "stall", "injected": 9,
                                      "duration_s": 1.0}], [
                {"kind": "fault_start", "t_s": 10.0, "fault": "stall", "target": "laser"},
                {"kind": "fault_end", "t_s": 11.0, "fault": "stall", "target": "laser"},
                status(11.5, 1, 2, 3),
                {"kind": "run_end", "t_s": 30.0},
            ], passed=False)
            out = run_tool(root)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertIn("| stall on laser, 1 s (lost) | 9 | nothing counted | no: not back by the end | — |", out.stdout)

    def test_no_runs_is_exit_two_with_the_folder_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = run_tool(pathlib.Path(tmp) / "none")
            self.assertEqual(out.returncode, 2)
            self.assertIn("none", out.stderr)


if __name__ == "__main__":
    unittest.main()
