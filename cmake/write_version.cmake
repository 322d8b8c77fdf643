# Run at every build (target rcbf_git_describe): writes the git revision of the source tree into OUT, touching the
# file only when it changed, so that result files always record the revision that was built.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE RCBF_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT RCBF_GIT)
  set(RCBF_GIT "unknown")
endif()
file(WRITE ${OUT}.tmp "// Generated at build time by cmake/write_version.cmake.\n#include \"rcbf/version.hpp\"\n\nnamespace rcbf {\nconst char* const kGitDescribe = \"${RCBF_GIT}\";\n}  // namespace rcbf\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
