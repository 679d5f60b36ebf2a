#!/usr/bin/python3
"""rostest node: imports one shared real recording (../shared/data/real/<recording>/) with
scripts/import_real_recordings.sh (rfid_sensor_model's import_csv), checks its raw read statistics
(rfid_sim_reader's read_statistics) against the counts of the CSV files, and runs the pipeline that fits it
(rfid_tag_mapper's offline twin map_tags + evaluate_map on the recording's own tags).

~recording: lcas_alfie_long | duke_hallway_test1;  ~data_dir: the folder of the shared real recordings.
If ~data_dir does not exist the test is reported as skipped, naming the path.
Started by launch-prefix (launch/ is no ROS package): the placeholder executable path in argv is dropped.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
from check_outputs import strip_placeholder  # noqa: E402  (the launch-prefix convention of this folder)


def executable(package, name):
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        path = os.path.join(prefix, "lib", package, name)
        if prefix and os.access(path, os.X_OK):
            return path
    raise RuntimeError("%s/%s not found on CMAKE_PREFIX_PATH" % (package, name))


def run(cmd, **kw):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, **kw)
    if p.returncode != 0:
        raise AssertionError("%s exited %d:\n%s" % (" ".join(cmd), p.returncode, p.stdout[-3000:]))
    return p.stdout


def rows(path):
    with open(path) as f:
        return {r["key"]: float(r["value"]) for r in csv.DictReader(f)}


def csv_rows(path):
    with open(path) as f:
        return sum(1 for line in f if line.strip()) - 1


def phase_pair_medians(folder, max_dts=(0.5, 1.0)):
    """Median phase-pair residual |wrap_pi(dphi - 4 pi f dd / c)| of reads of one tag and channel at most
    max_dt apart, computed from the CSV files alone (reads_phase.csv, poses.csv linearly interpolated,
    truth.yaml tag positions, antenna at base_link): an independent check of read_statistics' phase_pair_*."""
    import bisect
    import yaml
    with open(os.path.join(folder, "poses.csv")) as f:
        poses = [(float(r["time"]), float(r["x"]), float(r["y"])) for r in csv.DictReader(f)]
    with open(os.path.join(folder, "truth.yaml")) as f:
        tags = {t["epc"].upper(): t["position"] for t in yaml.safe_load(f)["tags"]}
    times = [p[0] for p in poses]
    by_key = {}
    with open(os.path.join(folder, "reads_phase.csv")) as f:
        for r in csv.DictReader(f):
            t = float(r["time"])
            if t < times[0] or t > times[-1]:
                continue  # outside the poses: no tf for it in the imported bag either
            i = min(max(bisect.bisect_left(times, t), 1), len(times) - 1)
            a, b = poses[i - 1], poses[i]
            w = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 1.0
            x, y = a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2])
            tag = tags[r["epc"].upper()]
            by_key.setdefault((r["epc"], float(r["frequency"])), []).append(
                (t, float(r["phase"]), math.hypot(tag[0] - x, tag[1] - y)))
    residuals = {dt: [] for dt in max_dts}
    for (_, f), reads in by_key.items():
        reads.sort()
        for i in range(len(reads)):
            for j in range(i + 1, len(reads)):
                dt = reads[j][0] - reads[i][0]
                if dt > max(max_dts):
                    break
                if dt <= 0:
                    continue
                x = reads[j][1] - reads[i][1] - 4 * math.pi * f * (reads[j][2] - reads[i][2]) / 299792458.0
                r = abs(x - math.pi * math.floor(x / math.pi + 0.5))
                for m in max_dts:
                    if dt <= m:
                        residuals[m].append(r)
    out = {}
    for m, v in residuals.items():
        v.sort()
        n = len(v)
        out[m] = 0.5 * (v[(n - 1) // 2] + v[n // 2])
    return out


# What each recording must show: the counts of its CSV files, and the pipeline that fits it.
RECORDINGS = {
    "lcas_alfie_long": {
        "reads_file": "lcas_alfie_long/reads_phase.csv",
        "world": "lcas_alfie",
        # RSS in dBm: the 2D combined model (detection rate + RSS) at the tags' height, z = 0.
        "model": "liu_2d_combined.yaml",
        "tags": ["300833B2DDD9014000000009", "300833B2DDD9014000000014"],
    },
    "duke_hallway_test1": {
        "reads_file": "duke_hallway_test1/reads_raw_units.csv",
        "world": "duke_hallway",
        # RSS refused (raw units): detections only.
        "model": "liu_2d_detection.yaml",
        "tags": ["00000000000000000E001144", "00000000000000000E001170", "00000000000000000F001141",
                 "00000000000000000E001150", "00000000000000000F00114D"],
    },
}


class RealRecording(unittest.TestCase):
    def test_import_statistics_and_pipeline(self):
        name = rospy.get_param("~recording")
        data_dir = os.path.abspath(rospy.get_param("~data_dir"))
        if not os.path.isdir(data_dir):
            # rosunit's JUnit writer records a skip as a pass: say it where the result file keeps it too.
            message = "SKIPPED: shared real recordings not found: %s does not exist" % data_dir
            print(message)
            sys.stderr.write(message + "\n")
            rospy.logwarn(message)
            self.skipTest(message)
        spec = RECORDINGS[name]
        tmp = tempfile.mkdtemp(prefix="real_%s_" % name)
        env = dict(os.environ, RFID_REAL_DATA=data_dir)
        run([os.path.join(ROOT, "scripts", "import_real_recordings.sh"), tmp], env=env)
        bag = os.path.join(tmp, name + ".bag")
        self.assertTrue(os.path.isfile(bag), bag)

        # Raw statistics of the imported bag: every read of the CSV arrived, with the units decided.
        world = os.path.join(ROOT, "src", "rfid_sim_reader", "worlds", spec["world"] + ".yaml")
        run([executable("rfid_sim_reader", "read_statistics"), "--bag", bag, "--world", world, "--name", name,
             "--csv-dir", tmp])
        s = rows(os.path.join(tmp, name + ".rows.csv"))
        expected_reads = csv_rows(os.path.join(data_dir, spec["reads_file"]))
        self.assertEqual(s["reads"], expected_reads)
        self.assertEqual(s["tags_read"], len(spec["tags"]))
        self.assertGreater(s["reads_with_geometry"], 0.95)  # poses and tag positions for (almost) every read
        if name == "lcas_alfie_long":
            self.assertEqual(s["rss_reported_fraction"], 1.0)
            self.assertGreaterEqual(s["rss_min"], -80.0)
            self.assertLessEqual(s["rss_max"], -20.0)
            self.assertLessEqual(s["phase_max_rad"], math.pi)  # ThingMagic: phase modulo pi
            # Phase pairs (issue 16): read_statistics on the bag agrees with the CSV files' own computation,
            # and real phase is informative over short spans (chance: pi / 4 = 0.785 rad).
            medians = phase_pair_medians(os.path.join(data_dir, "lcas_alfie_long"))
            self.assertAlmostEqual(s["phase_pair_residual_05s"], medians[0.5], delta=0.01)
            self.assertAlmostEqual(s["phase_pair_residual_1s"], medians[1.0], delta=0.01)
            self.assertAlmostEqual(s["phase_pair_chance"], math.pi / 4, delta=1e-9)
            self.assertLess(s["phase_pair_residual_05s"], 0.5 * s["phase_pair_chance"])
        else:
            self.assertEqual(s["rss_reported_fraction"], 0.0)  # raw M5e units refused: NaN
            self.assertTrue(math.isnan(s["rss_mean"]))

        # The pipeline that fits the recording: tag mapping from its own poses, 2D at the tags' height.
        model = os.path.join(ROOT, "src", "rfid_sensor_model", "models", spec["model"])
        tag_map = os.path.join(tmp, name + ".map.yaml")
        run([executable("rfid_tag_mapper", "map_tags"), "--bag", bag, "--model", model, "--out", tag_map,
             "--dims", "2", "--fixed-height", "0", "--compact", "off", "--seed", "1"])
        with open(tag_map) as f:
            text = f.read()
        for epc in spec["tags"]:
            self.assertIn(epc, text.upper())
        report = run([executable("rfid_tag_mapper", "evaluate_map"), "--map", tag_map, "--world", world])
        rospy.loginfo("%s: evaluate_map:\n%s", name, report)
        print(report)


if __name__ == "__main__":
    strip_placeholder(sys.argv)
    rospy.init_node("real_recording_test", anonymous=True)
    rostest.rosrun("launch", "real_recording_" + rospy.get_param("~recording", "unknown"), RealRecording, sys.argv)
