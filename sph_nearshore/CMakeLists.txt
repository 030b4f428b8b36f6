# sph_nearshore: see ARCHITECTURE.md (filled in by the sph_nearshore issue)
