# RTL: one folder per IP under ip/ (OpenTitan style), shared tooling under util/, the PL top under top/.
covis_add_module_dirs(util ip/prim ip/fast ip/orb ip/match top)
