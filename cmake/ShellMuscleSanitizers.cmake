# Instrumented builds (clang or gcc for the sanitizers, clang for the fuzzers), in a build folder
# of their own (scripts/test.sh --sanitize, scripts/fuzz.sh):
#   SHELLMUSCLE_SANITIZE        AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer
#                               on everything built here; undefined behaviour stops the program.
#   SHELLMUSCLE_BUILD_FUZZERS   the libFuzzer targets of tests/fuzz; implies SHELLMUSCLE_SANITIZE
#                               and adds libFuzzer's coverage instrumentation to every target.
# Debian's libraries (Simbody, Ipopt, assimp, libpng) are not instrumented: their memory errors
# are seen only where they touch memory of ours.
option(SHELLMUSCLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHELLMUSCLE_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang)" OFF)

if(SHELLMUSCLE_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "SHELLMUSCLE_BUILD_FUZZERS needs clang (libFuzzer), not "
                            "${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    set(SHELLMUSCLE_SANITIZE ON)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(SHELLMUSCLE_SANITIZE)
    # line tables give stack traces with file and line at a small cost in build time
    set(shellmuscle_sanitizer_flags -fsanitize=address,undefined -fno-sanitize-recover=all
                                    -fno-omit-frame-pointer)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        list(APPEND shellmuscle_sanitizer_flags -gline-tables-only)
    else()
        list(APPEND shellmuscle_sanitizer_flags -g1)
    endif()
    add_compile_options(${shellmuscle_sanitizer_flags})
    add_link_options(-fsanitize=address,undefined)
endif()
