"""Rule stress_test: float64 against the 50-digit reference over 12 decades, with edge cases."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak import stress_test

bench = snakemake.config.get("benchmarks") or {}
res = stress_test.run(int(bench.get("stress_test_n", 2000)), seed=int(bench.get("seed", 0)), cond="cs",
                      processes=snakemake.threads, mp_py=snakemake.input.mp_code,
                      json_path=snakemake.input.derivation)
summary = res["summary"]
timing = {"seconds_reference": summary.pop("seconds_reference"), "processes": snakemake.threads}
with open(snakemake.output.json, "w") as fh:  # reproducible: errors, statuses, condition numbers
    json.dump(summary, fh, indent=1, sort_keys=True, default=str)
    fh.write("\n")
with open(snakemake.output.timing, "w") as fh:  # the run time: not byte-reproducible, by design
    json.dump(timing, fh, indent=1, sort_keys=True)
    fh.write("\n")
