# Operator and SIL tools (each folder decides whether it builds for this target).
add_subdirectory(ctl)
add_subdirectory(sil)
