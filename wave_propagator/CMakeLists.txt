# wave_propagator: see ARCHITECTURE.md (filled in by the wave_propagator issue)
