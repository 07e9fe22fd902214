# Sourced by the scripts in scripts/ (not run): one behaviour for their arguments.
#   check_args "VALID OPTIONS..." "$@"
# -h or --help anywhere prints a usage line and the script's header comment, and exits 0, before anything
# is built or installed; an argument not among VALID OPTIONS exits 2 and names the valid ones.

usage() { sed -n '2,/^set /{/^set /d;s/^# \{0,1\}//;p}' "$0"; }

check_args() {
    local valid=$1 a
    shift
    for a in "$@"; do
        if [[ $a == -h || $a == --help ]]; then
            echo "usage: scripts/$(basename "$0")${valid:+ [${valid// / | }]}"
            usage
            exit 0
        fi
    done
    for a in "$@"; do
        if [[ " $valid " != *" $a "* ]]; then
            echo "$(basename "$0"): unknown argument '$a'; valid: ${valid// /, }${valid:+, }--help" >&2
            exit 2
        fi
    done
}
