"""Rule fit: one curve fit of config `fits` -> results/fits/<name>/fit.{json,pdf,png} (no wall time:
the JSON is byte-reproducible; `grainbreak fit` reports the time)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

from grainbreak.core.jsonio import write_json
from grainbreak.model.parameters import resolve_choices
from grainbreak.outputs.fit_plot import plot_fit
from grainbreak.verify.fit import Problem, fit, read_curve

ft = cfg["fits"][snakemake.wildcards.fit]
over = {"broken_contact_tension": ft["broken_contact_tension"]} if ft.get("broken_contact_tension") else {}
choices = resolve_choices(cfg, over)
sol = cfg["solver"]
opts = {"rotations": ft["rotations"], "broken_tension": choices["broken_contact_tension"],
        "broken_history": ft["broken_history"], "breakage_release": sol["breakage_release"],
        "release_substeps": sol["release_substeps"]}
D, F = read_curve(snakemake.input.curve)
out = fit(Problem(D, F, cfg, ft["parameter_set"], {}, ft["free"], ft["derive"], opts, where=snakemake.input.curve),
          check=ft["check"])
out.pop("wall_time_s")  # timings live in timing files only
out["curve_file"] = snakemake.input.curve
write_json(snakemake.output.json, out, default=float)
plot_fit(out, snakemake.output.pdf, snakemake.output.png)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
