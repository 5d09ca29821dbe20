# The warning flags of every walkopt target: -Wall -Wextra; with WALKOPT_WERROR (CI turns it on:
# .ci/run) any warning fails the build. tests/lint/werror_test.sh shows that it does.
option(WALKOPT_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
add_compile_options(-Wall -Wextra)
if(WALKOPT_WERROR)
  add_compile_options(-Werror)
endif()
