# The default: this machine (2 cores). `snakemake --workflow-profile workflow/profiles/local`
cores: 2
rerun-incomplete: true
printshellcmds: false
