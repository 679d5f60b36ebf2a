#!/usr/bin/python3
"""Counts test cases in a catkin test_results folder (JUnit XML from gtest, rostest and rosunit), each once.

- catkin_test_results counts a gtest twice (the <testsuites> and the <testsuite> element); this counts each
  <testcase> once.
- rostest writes two files per <test>: rosunit-<name>.xml with the test's own cases, and rostest-<file>.xml
  with one wrapper case (classname rostest.runner.RosTest) for the whole launch. The wrapper counts only
  when it failed (a required node died, the test timed out, the test node never wrote its results): then
  it is one failed test; a passing wrapper is not a test of its own.
- A file that is not valid XML counts as one failed test; a rostest suite with errors but no case (a node
  that never came up) counts as one failed test.
Prints `tests failed skipped` on stdout, and the name (and message) of every failed and every skipped test
on stderr. Exits 2 when the folder does not exist; any other problem raises, and the caller must treat a
non-zero exit as a failed suite.
"""
import os
import sys
import xml.etree.ElementTree as ET

WRAPPER_CLASS = "rostest.runner.RosTest"


def case_outcome(case):
    """'failed', 'skipped' or 'passed', and the message that goes with it."""
    for tag in ("failure", "error"):
        node = case.find(tag)
        if node is not None:
            return "failed", (node.get("message") or node.text or "").strip()
    node = case.find("skipped")
    if node is not None:
        return "skipped", (node.get("message") or node.text or "").strip()
    if case.get("status") == "notrun" or case.get("result") == "skipped":
        return "skipped", ""
    return "passed", ""


def count(root_dir):
    tests = failed = skipped = 0
    lines = []
    for dirpath, _, files in sorted(os.walk(root_dir)):
        for name in sorted(files):
            if not name.endswith(".xml"):
                continue
            path = os.path.join(dirpath, name)
            rel = os.path.relpath(path, root_dir)
            try:
                tree = ET.parse(path)
            except ET.ParseError:
                tests += 1
                failed += 1
                lines.append(f"FAILED  {rel}: unreadable result file")
                continue
            cases = list(tree.getroot().iter("testcase"))
            if not cases:
                suite = tree.getroot()
                if int(suite.get("errors", 0) or 0) + int(suite.get("failures", 0) or 0) > 0:
                    tests += 1
                    failed += 1
                    lines.append(f"FAILED  {rel}: suite reports errors but holds no test case")
                continue
            for case in cases:
                outcome, message = case_outcome(case)
                label = f"{rel}: {case.get('classname', '')}.{case.get('name', '')}"
                if case.get("classname") == WRAPPER_CLASS and outcome != "failed":
                    continue  # the launch wrapper of cases counted from its rosunit file
                tests += 1
                if outcome == "failed":
                    failed += 1
                    lines.append(f"FAILED  {label}" + (f": {message.splitlines()[-1]}" if message else ""))
                elif outcome == "skipped":
                    skipped += 1
                    lines.append(f"SKIPPED {label}" + (f": {message.splitlines()[-1]}" if message else ""))
    return tests, failed, skipped, lines


def main():
    if len(sys.argv) != 2:
        print("usage: count_test_results.py <test_results dir>", file=sys.stderr)
        return 2
    root_dir = sys.argv[1]
    if not os.path.isdir(root_dir):
        print(f"count_test_results.py: no such folder: {root_dir}", file=sys.stderr)
        return 2
    tests, failed, skipped, lines = count(root_dir)
    for line in lines:
        print(line, file=sys.stderr)
    print(tests, failed, skipped)
    return 0


if __name__ == "__main__":
    sys.exit(main())
