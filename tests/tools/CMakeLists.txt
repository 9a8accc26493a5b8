# The Python tools, run by Debian's interpreter (h5py, matplotlib and yaml are Debian packages).
# The tests import the package tools/floe_post, so tools/ is on their PYTHONPATH (by hand:
# PYTHONPATH=tools /usr/bin/python3 tests/tools/test_X.py).
function(floe_tool_test name script timeout)
  add_test(NAME tools.${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(tools.${name} PROPERTIES LABELS unit TIMEOUT ${timeout}
                       ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tools")
endfunction()

floe_tool_test(ValidationReport test_validation_report.py 300)
floe_tool_test(ValidationFigures test_validation_figures.py 120)
floe_tool_test(YieldEvents test_yield_events.py 60)
floe_tool_test(PlotRun test_plot_run.py 120)
floe_tool_test(WaveReflection test_wave_reflection.py 60)
floe_tool_test(HydroelasticFloe test_hydroelastic_floe.py 60)
floe_tool_test(CrackOpening test_crack_opening.py 60)
floe_tool_test(SecondHarmonicEnvelope test_second_harmonic_envelope.py 60)
floe_tool_test(FocusedGroupEnvelope test_focused_group_envelope.py 60)
floe_tool_test(SolitaryWaveEnvelope test_solitary_wave_envelope.py 120)
floe_tool_test(RunPaperValidation test_run_paper_validation.py 60)
floe_tool_test(FocusedTankGeometry test_focused_tank_geometry.py 60)
floe_tool_test(SecondHarmonicSplit test_second_harmonic_split.py 120)
floe_tool_test(ResearchTools test_research_tools.py 60)
