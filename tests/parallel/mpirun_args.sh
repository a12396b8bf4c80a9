# Sourced by the tests that start gsdem under mpirun, whose arguments are MPIRUN_COMMAND... -- REST:
# sets the array `mpirun` to the launcher and its options, and leaves REST as the positional
# parameters (a sourced file's shift is the caller's).
mpirun=()
while [ "$1" != "--" ]; do mpirun+=("$1"); shift; done
shift
