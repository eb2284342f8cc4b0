# Sourced by the build scripts (with $root set to the checkout): lets ccache share its results
# between checkouts of seaforce in different folders (git worktrees, CI's fresh clone), which it
# does not by default because the compile commands name absolute paths. base_dir rewrites the
# paths under the checkout relative to the build's folder; hash_dir off keeps the build folder's
# own path out of the hash of objects with debug info (their DWARF then names the checkout that
# first compiled them, which only the debugger's file lookup sees).
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
