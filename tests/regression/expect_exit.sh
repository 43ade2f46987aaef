#!/bin/sh
# expect_exit.sh CODE PATTERN COMMAND...: runs COMMAND, passes when it exits
# with CODE and its output (stdout and stderr) matches the grep -E PATTERN.
code=$1; pattern=$2; shift 2
out=$("$@" 2>&1); rc=$?
printf '%s\n' "$out"
[ "$rc" -eq "$code" ] || { echo "expect_exit: exit code $rc, expected $code"; exit 1; }
printf '%s\n' "$out" | grep -Eq "$pattern" || { echo "expect_exit: output does not match: $pattern"; exit 1; }
