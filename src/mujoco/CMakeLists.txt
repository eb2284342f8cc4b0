# Filled in by the MuJoCo backend.
