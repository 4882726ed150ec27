"""Rule fig5: draw Fig. 5 from results/data/fig5.json."""
import json

from grainbreak.figures import plot_fig5

plot_fig5(json.load(open(snakemake.input[0])), snakemake.output.pdf, snakemake.output.png)
