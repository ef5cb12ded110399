"""`course-mesh`, the format library's command line: `main.py` wires the subcommands, one
module each (`info`, `convert`, `normal`).  The kit that `shading-lab` uses too: `args.py`
(argument helpers), `interrupt.py` (Ctrl-C: one line, exit 130) and `output.py` (`-q`/`-v`,
`--json`, progress bars); docs/command_line.md says what they mean to a user."""
