#!/usr/bin/env bash
# The whole test suite: system set-up, the Rust tests (unit, physics, CLI, FMI in-process,
# fuzzing of the C API, model description, packaged FMU through the `fmi` crate), one FMI
# session under valgrind, the FMPy/pythonfmu tests and, in CI (or with JB_MUTANTS=1), a rotating
# shard of the mutation tests.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash build/setup.sh
# Formatting first (seconds): rustfmt's layout, as `cargo fmt` writes it.
cargo fmt --check
# The packaged FMU first (release build), so the import tests and the Python tests share it.
export JB_FMU=$PWD/$(bash build/package.sh)
cargo test --no-fail-fast 2>&1
# Memory check: one FMI session (examples/fmi_session.rs) under valgrind must show no error and
# no definitely lost byte (still-reachable blocks are the process-wide tables built once).
cargo build --quiet --example fmi_session
valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
    --show-leak-kinds=definite target/debug/examples/fmi_session
bash tests/python/run.sh
# Mutation testing: a rotating shard of the mutants of the clean modules (build/mutants.sh),
# in place: this tree is a throw-away clone in CI; a developer runs build/mutants.sh directly.
if [ "${CI:-}" = true ] || [ "${JB_MUTANTS:-0}" = 1 ]; then
    MUTANTS_IN_PLACE=1 bash build/mutants.sh --ci
fi
