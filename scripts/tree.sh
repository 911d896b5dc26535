# Sourced by the README's two commands: what `git status` shows of the source tree, and a check
# that a command left it as it was (generated files belong in build/, out/, target/ or .venv/,
# all git-ignored). Outside a git checkout there is nothing to compare, and the check passes.
tree_state() {
    if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        git status --porcelain=v1 --untracked-files=all
        git diff HEAD --binary 2>/dev/null | sha256sum
    fi
}

tree_unchanged() {  # tree_unchanged BEFORE COMMAND
    local after
    after=$(tree_state)
    if [[ "$1" != "$after" ]]; then
        echo "$2: the source tree changed (a command wrote outside build/, out/ and target/):" >&2
        diff <(echo "$1") <(echo "$after") >&2 || true
        return 1
    fi
    echo "$2: the source tree is as it was"
}
