# Owned by the runtime work: defines tg_runtime_test (runtime + one spec's
# generated files, for tests) and the per-spec shared objects for `trajgen solve`.
