"""Sums the results of `meson test` runs into one line "N passed, N failed".

A doctest executable contributes its test-case counts (from its "[doctest] test
cases:" summary); any other test (scripts) counts as one. A build whose log is
missing counts as one failure, so a broken build can never look green."""
import json
import re
import sys

SUMMARY = re.compile(r"\[doctest\] test cases:\s*(\d+)\s*\|\s*(\d+) passed\s*\|\s*(\d+) failed")
SCRIPT_LINE = re.compile(r"^(ok  |FAIL) \S", re.M)  # test/cli_tests.sh: one line per script

passed = failed = 0
for build in sys.argv[1:]:
    try:
        with open(f"{build}/meson-logs/testlog.json") as log:
            records = [json.loads(line) for line in log if line.strip()]
    except OSError:
        print(f"{build}: no test log (build failed)")
        failed += 1
        continue
    for rec in records:
        ok = rec.get("result") == "OK"
        out = rec.get("stdout", "") or ""
        m = SUMMARY.search(out)
        scripts = SCRIPT_LINE.findall(out)
        if scripts:
            passed += sum(1 for s in scripts if s == "ok  ")
            failed += sum(1 for s in scripts if s == "FAIL")
            if not ok and "FAIL" not in scripts:
                failed += 1
        elif m:
            passed += int(m.group(2))
            failed += int(m.group(3))
            if not ok and int(m.group(3)) == 0:
                failed += 1  # crashed or timed out after the summary
        else:
            passed += ok
            failed += not ok
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
