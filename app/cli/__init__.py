"""The `shading-lab` commands, one module each: `main.py` (the entry point: it picks the
command and imports only that one), `window.py` (the window, or its headless fallback),
`render.py` with `render_batch.py` (`shading-lab render`, offscreen, no Qt), `web.py`
(`shading-lab web`), `paraview.py` (`shading-lab paraview`); what they share: `args.py`
(usage errors, `--size`) and `topics.py` (`--help-topic`)."""
