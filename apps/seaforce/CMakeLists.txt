# Filled in by the part of the project that owns this folder.
