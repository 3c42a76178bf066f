"""The one-line verdict every validation case ends with."""

import sys


class Verdict:
    """Collects a case's checks; ends the output with one line

        validation <case>: <quantity> = <value> (tolerance <tol>) PASS|FAIL

    for the first failed check, or for the case's primary (first) check when
    all pass. finish() returns the exit status (0 on PASS).
    """

    def __init__(self, case):
        self.case = case
        self.checks = []

    def check(self, quantity, value, tolerance, passed):
        line = (f"{quantity} = {value:.4g} (tolerance {tolerance}) "
                f"{'PASS' if passed else 'FAIL'}")
        print(f"check: {line}")
        self.checks.append((passed, line))
        return passed

    def finish(self):
        failed = [line for passed, line in self.checks if not passed]
        if not self.checks:
            failed = ["no checks = 0 (tolerance >= 1) FAIL"]
        print(f"validation {self.case}: {(failed or [self.checks[0][1]])[0]}")
        sys.stdout.flush()
        return 1 if failed else 0
