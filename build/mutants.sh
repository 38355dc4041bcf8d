#!/usr/bin/env bash
# Mutation testing with cargo-mutants (https://mutants.rs), one module at a time with the tests
# that exercise it (a full `cargo test` per mutant would not fit on 2 cores).
#
#   bash build/mutants.sh MODULE...     # e.g. `roughness contact`; `all` for every module
#   bash build/mutants.sh --diff [BASE] # only mutants on lines changed since the merge base
#                                       # with BASE (default main), module by module
#   bash build/mutants.sh --ci          # the fixed CI shard (a few minutes; see below)
#   bash build/mutants.sh --list [MODULE...]  # list the mutants, build nothing
#
# Results: target/mutants/MODULE/mutants.out/{caught,missed,timeout,unviable}.txt and
# outcomes.json. The exit status is cargo-mutants' (0: every viable mutant caught, 2: some
# missed, 3: some timed out). Equivalent mutants are excluded in .cargo/mutants.toml, each
# with its reason in tests/mutants-accepted.md.
#
# Environment: MUTANTS_JOBS (parallel builds, default 1), MUTANTS_OPT_LEVEL (the crate's,
# default 1), MUTANTS_IN_PLACE=1 to mutate this tree in place instead of a copy (CI does: its
# clone is throw-away, and it reuses target/), MUTANTS_RE: test only the mutants whose name
# matches this regular expression (e.g. to re-test the survivors after killing them),
# MUTANTS_ARGS: more cargo-mutants arguments (split at spaces).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
MUTANTS_VERSION=27.1.0
if ! cargo mutants --version >/dev/null 2>&1; then
    echo "mutants.sh: installing cargo-mutants $MUTANTS_VERSION" >&2
    cargo install --locked cargo-mutants --version "$MUTANTS_VERSION" -j 1 >&2
fi

# Files of each module and the `cargo test` selection that exercises it.
declare -A FILES=(
    [grid]="src/grid.rs"
    [film]="src/film.rs"
    [roughness]="src/roughness.rs"
    [contact]="src/contact.rs"
    [anderson]="src/anderson.rs"
    [dynamics]="src/dynamics.rs"
    [linsolve]="src/linsolve.rs"
    [reynolds]="src/reynolds.rs"
    [params]="src/params.rs"
    [elastic]="src/elastic.rs"
    [thermal]="src/thermal.rs src/thermal/*.rs"
    [fmi2]="src/fmi2/*.rs"
    [driver]="src/driver.rs"
    [presets]="src/presets.rs"
    [profiles]="src/profiles.rs"
    [model]="src/model.rs src/model/*.rs"
)
declare -A TESTS=(
    [grid]="--lib"
    [film]="--lib"
    [roughness]="--lib --test core -- :: pressure_flow shear_flow wu_zheng roughness_orientation"
    [contact]="--lib"
    [anderson]="--lib"
    [dynamics]="--lib"
    [linsolve]="--lib --test reynolds -- :: complementarity held_cells contact_zone short_bearing"
    [reynolds]="--lib --test reynolds -- :: complementarity held_cells contact_zone upwind short_bearing raimondi"
    [params]="--lib"
    [elastic]="--lib --test elastic"
    [thermal]="--lib --test thermal"
    [fmi2]="--lib --test fmi_abi --test fmi_model_description --test fmi_robust --test fmi_params"
    [driver]="--lib --test core --test cli"
    [presets]="--lib --test cli -- presets:: preset"
    [profiles]="--lib --test profiles -- profiles"
    [model]="--lib --test cli --test core --test elastic --test fmi_abi --test limits --test stepping --test tehd -- --skip full_model_startup_trends_and_isothermal_comparison --skip a_huge_communication_step_costs_what_the_physics_needs"
)
# (`::` selects every unit test: their names are module paths, the integration tests' are not.
# `model` leaves out its two slowest tests (the whole default-grid start-up, 20–130 s, and the
# 1000 s step, 14 s, at opt-level 1); cargo runs the binaries in this order and stops at the
# first that fails, so the cheap ones come first.)
# Cheapest to test first.
ORDER="roughness contact anderson dynamics grid film linsolve params reynolds fmi2 thermal elastic driver presets profiles model"

NICE="nice -n 10"
# The crate at opt-level 1 (its dependencies stay at opt-level 3, Cargo.toml's package
# override) and without debug info: with incremental compilation a mutant rebuilds only the
# codegen units it touches. Measured on `reynolds` (one mutated constant, `--lib --test
# reynolds`): opt-level 1 builds in 3.5 s and runs the selected tests in 1.3 s, opt-level 0
# builds in 2.3 s and runs them in 67 s; the test profile's opt-level 2 would rebuild for a
# minute. Only the first build of a run is a full one (about a minute).
export CARGO_PROFILE_TEST_OPT_LEVEL=${MUTANTS_OPT_LEVEL:-1} CARGO_PROFILE_TEST_DEBUG=0
common=(--no-shuffle)
if [ "${MUTANTS_IN_PLACE:-0}" = 1 ]; then
    common+=(--in-place)
else
    common+=(-j "${MUTANTS_JOBS:-1}")
fi

files_args() {
    local m=$1 f
    for f in ${FILES[$m]}; do
        [ -e "$f" ] && printf -- '--file\n%s\n' "$f"
    done
    return 0
}

run_module() { # module, extra cargo-mutants args...
    local m=$1
    shift
    [ -n "${FILES[$m]:-}" ] || { echo "mutants.sh: unknown module '$m' (known: $ORDER)" >&2; exit 1; }
    mapfile -t fa < <(files_args "$m")
    [ ${#fa[@]} -gt 0 ] || return 0
    echo "mutants.sh: $m (tests: ${TESTS[$m]})" >&2
    mkdir -p "target/mutants/$m"
    # The test targets (before ` -- `) go to every cargo command, so that a mutant's build
    # (`cargo test --no-run`) compiles and links only them, not all 21 integration tests (a
    # `--lib` module's mutant, `dynamics`: 1.2–2 s of build instead of 18–35 s, the whole
    # module of 151 mutants in 8 minutes); the filter (after it) goes to the test binaries.
    local sel=${TESTS[$m]%% -- *} filter="" t
    [ "$sel" != "${TESTS[$m]}" ] && filter=${TESTS[$m]#* -- }
    local cargo_args=()
    for t in $sel; do cargo_args+=("--cargo-arg=$t"); done
    [ -n "${MUTANTS_RE:-}" ] && cargo_args+=(--re "$MUTANTS_RE")
    # shellcheck disable=SC2086
    $NICE cargo mutants "${common[@]}" "${fa[@]}" "${cargo_args[@]}" --output "target/mutants/$m" --build-timeout 300 ${MUTANTS_ARGS:-} "$@" -- -- $filter
}

status=0
case "${1:-}" in
--list)
    shift
    mods=${*:-$ORDER}
    for m in $mods; do
        mapfile -t fa < <(files_args "$m")
        [ ${#fa[@]} -gt 0 ] && cargo mutants --list "${fa[@]}"
    done
    ;;
--diff)
    base=${2:-main}
    diff_file=target/mutants/changes.diff
    mkdir -p target/mutants
    git diff "$(git merge-base HEAD "$base")" -- src > "$diff_file"
    for m in $ORDER; do
        # shellcheck disable=SC2086
        if grep -q -E "^\+\+\+ b/($(echo ${FILES[$m]} | sed 's/\*/[^\/]*/g; s/ /|/g'))$" "$diff_file"; then
            run_module "$m" --in-diff "$diff_file" || status=$?
        fi
    done
    ;;
--ci)
    # A fixed-size shard that fits CI (a few minutes): 1/CI_SHARDS of the mutants of the modules
    # whose full run is clean (README "Mutation testing"), the shard chosen by the commit count
    # so that successive commits rotate through all of them. No baseline run (the suite has
    # just passed) and a fixed timeout.
    CI_MODULES="anderson film grid dynamics roughness linsolve contact"
    CI_SHARDS=16
    n=$(git rev-list --count HEAD 2>/dev/null || echo 0)
    k=$((n % CI_SHARDS))
    echo "mutants.sh: CI shard $k/$CI_SHARDS of: $CI_MODULES" >&2
    for m in $CI_MODULES; do
        rc=0
        run_module "$m" --shard "$k/$CI_SHARDS" --baseline skip --timeout 120 || rc=$?
        # Exit 3 is "some mutants timed out" and none missed: a mutant that makes the tests
        # hang is one they notice (the README's table counts timeouts as caught), e.g. GMRES
        # with a broken Givens rotation that never converges.
        if [ "$rc" = 3 ]; then
            echo "mutants.sh: $m: timeouts only, counted as caught" >&2
        elif [ "$rc" != 0 ]; then
            status=$rc
        fi
    done
    ;;
all)
    for m in $ORDER; do run_module "$m" || status=$?; done
    ;;
"")
    sed -n '2,20p' "$0" >&2
    exit 1
    ;;
*)
    for m in "$@"; do run_module "$m" || status=$?; done
    ;;
esac
exit "$status"
