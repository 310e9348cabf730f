# Writes OUT with the commit of the source tree SRC, at every build, and
# touches OUT only when the commit changes (so nothing rebuilds otherwise).
# A tree without .git (a copy sent to a GPU host) takes $ENV{SPH_GIT_COMMIT}.
execute_process(COMMAND git describe --always --dirty --abbrev=12
    WORKING_DIRECTORY ${SRC}
    OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT commit)
    if(DEFINED ENV{SPH_GIT_COMMIT})
        set(commit "$ENV{SPH_GIT_COMMIT}")
    else()
        set(commit "unknown")
    endif()
endif()
set(content "// Generated at build time by cmake/gitCommit.cmake\n#define SPH_GIT_COMMIT \"${commit}\"\n")
set(old "")
if(EXISTS ${OUT})
    file(READ ${OUT} old)
endif()
if(NOT old STREQUAL content)
    file(WRITE ${OUT} "${content}")
endif()
