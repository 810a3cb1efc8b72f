#!/usr/bin/python3
"""Aggregate every JUnit XML result under a catkin test_results folder (gtest, rostest, nose).

Prints each failed test case with its message, a line per result file, and as the very last line
`N passed, N failed, N skipped`. Exits 1 when anything failed, when no test ran, or when the build
of the tests failed.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET


def cases(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        # An unreadable result file is a failed test, never a silent pass.
        yield (os.path.basename(path), 'failed', 'unreadable result file: %s' % e)
        return
    suites = [root] if root.tag == 'testsuite' else root.iter('testsuite')
    for suite in suites:
        for case in suite.findall('testcase'):
            name = '%s.%s' % (case.get('classname', suite.get('name', '?')), case.get('name', '?'))
            failure = case.find('failure')
            if failure is None:
                failure = case.find('error')
            if failure is not None:
                msg = (failure.get('message') or failure.text or '').strip()
                yield (name, 'failed', msg)
            elif case.find('skipped') is not None or case.get('status') == 'notrun':
                yield (name, 'skipped', '')
            else:
                yield (name, 'passed', '')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('results')
    ap.add_argument('--build-rc', type=int, default=0)
    args = ap.parse_args()
    counts = {'passed': 0, 'failed': 0, 'skipped': 0}
    failures = []
    files = []
    for dirpath, _, names in os.walk(args.results):
        for n in sorted(names):
            if n.endswith('.xml'):
                files.append(os.path.join(dirpath, n))
    for f in sorted(files):
        per = {'passed': 0, 'failed': 0, 'skipped': 0}
        for name, status, msg in cases(f):
            per[status] += 1
            counts[status] += 1
            if status == 'failed':
                failures.append((os.path.relpath(f, args.results), name, msg))
        print('  %-70s %3d passed, %d failed' % (os.path.relpath(f, args.results), per['passed'], per['failed']))
    for f, name, msg in failures:
        print('FAILED %s (%s)' % (name, f))
        for line in msg.splitlines()[:15]:
            print('    ' + line)
    if args.build_rc != 0:
        print('the test build or run exited with %d: counted as a failure' % args.build_rc)
        counts['failed'] += 1
    if not files:
        print('no test results found under %s' % args.results)
    print('%d passed, %d failed, %d skipped' % (counts['passed'], counts['failed'], counts['skipped']))
    return 1 if counts['failed'] or not files or counts['passed'] == 0 else 0


if __name__ == '__main__':
    sys.exit(main())
