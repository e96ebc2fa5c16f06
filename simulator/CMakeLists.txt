# @brief simulator: our OpenXR runtime (shared library + manifest). Links no other wifixr module.
# Filled by the simulator issue.
