# The checks scripts/tidy.sh runs in CI (issue 26): a small set the whole tree passes, each
# for a fault the compiler does not catch. The repository's .clang-tidy is the wider set a
# developer's editor runs. readability-function-size holds the size rule (docs/architecture.md:
# no function over ~80 lines; a listed exception carries NOLINT(readability-function-size)).
Checks: >
  -*,
  bugprone-use-after-move,
  bugprone-dangling-handle,
  bugprone-undefined-memory-manipulation,
  bugprone-move-forwarding-reference,
  google-explicit-constructor,
  misc-unused-using-decls,
  modernize-use-override,
  performance-unnecessary-copy-initialization,
  readability-function-size
WarningsAsErrors: '*'
HeaderFilterRegex: ''
CheckOptions:
  - { key: readability-function-size.LineThreshold, value: 80 }
