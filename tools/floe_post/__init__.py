"""floecoupler's post-processing: reading a run folder and a case file (run_folder), linear
water waves and the dispersion relation (waves), the two-probe reflection analysis
(reflection), the hydroelastic plate (plate) and a floe's response to many components
(floe_response) under a solitary wave (solitary) or a focused group (focused), crack openings
(cracks), a run's plots (run_plots) and the validation report (report). The research tools'
command lines are in floe_post.research, run by tools/research.py NAME."""
