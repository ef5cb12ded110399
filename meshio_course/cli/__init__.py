"""`course-mesh`, the format library's command line: `main.py` wires the subcommands, one
module each (`info`, `convert`, `normal`); `args.py` holds the argument helpers that
`shading-lab` uses too."""
