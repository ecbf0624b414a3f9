"""The checks of the script tests (tests/scripts/test_*.py): check() records and prints a failed
expectation, verdict() prints the count and returns the exit status (0 when every check passed)."""

failures = []
count = 0


def check(cond, what):
    global count
    count += 1
    if not cond:
        failures.append(what)
        print(f"FAIL: {what}")


def verdict():
    print(f"{count - len(failures)} of {count} checks passed")
    return 1 if failures else 0
