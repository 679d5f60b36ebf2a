#!/usr/bin/python3
"""Counts test cases in a catkin test_results folder (JUnit XML from gtest and rostest).

catkin_test_results counts a gtest twice (the <testsuites> and the <testsuite> element); this counts each
<testcase> once. Prints `tests failed skipped` and exits 0; a file that is not valid XML counts as a failure.
"""
import os
import sys
import xml.etree.ElementTree as ET

root_dir = sys.argv[1]
tests = failed = skipped = 0
for dirpath, _, files in os.walk(root_dir):
    for name in files:
        if not name.endswith(".xml"):
            continue
        path = os.path.join(dirpath, name)
        try:
            tree = ET.parse(path)
        except ET.ParseError:
            print(f"unreadable result file: {path}", file=sys.stderr)
            tests += 1
            failed += 1
            continue
        cases = list(tree.getroot().iter("testcase"))
        if not cases:
            # A rostest whose node never came up writes a suite with an error but no case.
            suite = tree.getroot()
            if int(suite.get("errors", 0) or 0) + int(suite.get("failures", 0) or 0) > 0:
                tests += 1
                failed += 1
        for case in cases:
            tests += 1
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                skipped += 1
print(tests, failed, skipped)
