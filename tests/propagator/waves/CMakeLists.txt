# Incident wave signals and wave analysis (label: propagator).
hycoast_add_gtest(test_waves
  LABELS propagator
  SOURCES test_incident_signal.cpp test_analysis.cpp test_wave_analysis_cli.cpp
  LIBRARIES hycoast_propagator
  TIMEOUT 60)
add_dependencies(test_waves wave_analysis)
target_compile_definitions(test_waves PRIVATE
  HYCOAST_WAVE_ANALYSIS="$<TARGET_FILE:wave_analysis>")
