"""Rule stress_test: float64 against the 50-digit reference over 12 decades, with edge cases."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

from grainbreak.core.jsonio import write_json
from grainbreak.model.parameters import resolve_choices
from grainbreak.verify import stress_test
from grainbreak.verify.stress_cases import constants_of, edge_sets

bench = cfg["benchmarks"]
res = stress_test.run(bench["stress_test_n"], bench["seed"], constants_of(cfg),
                      edge_sets(cfg, bench["stress_test_sets"]), snakemake.input.derived, snakemake.input.mp_code,
                      resolve_choices(cfg), cond="cs", processes=snakemake.threads)
summary = res["summary"]
timing = {"seconds_reference": summary.pop("seconds_reference"), "processes": snakemake.threads}
write_json(snakemake.output.json, summary, default=str)  # reproducible: errors, statuses, condition numbers
write_json(snakemake.output.timing, timing)  # the run time: not byte-reproducible, by design
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
