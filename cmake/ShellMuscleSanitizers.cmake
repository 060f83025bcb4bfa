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
    # UBSan's object-size check is off: Simbody's matrices hand out their rows as references to
    # strided Row objects laid over the matrix's storage (Mat::row, Rotation::operator[]), which
    # the check reports in every use (Mat.h, and at each call site of ours) although no access
    # leaves the matrix; ASan checks the accesses themselves. The check cannot be suppressed at
    # run time under -fno-sanitize-recover.
    set(shellmuscle_sanitizer_flags -fsanitize=address,undefined -fno-sanitize=object-size
                                    -fno-sanitize-recover=all -fno-omit-frame-pointer)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        list(APPEND shellmuscle_sanitizer_flags -gline-tables-only)
    else()
        list(APPEND shellmuscle_sanitizer_flags -g1)
    endif()
    add_compile_options(${shellmuscle_sanitizer_flags})
    add_link_options(-fsanitize=address,undefined)
endif()

# The time limits (s) of the example runs in ctest: the instrumented build runs them several
# times slower (a 120 s limit is about four times a run under load on 2 cores).
set(SHELLMUSCLE_EXAMPLE_TIMEOUT 120)
set(SHELLMUSCLE_SLOW_EXAMPLE_TIMEOUT 300)
if(SHELLMUSCLE_SANITIZE)
    set(SHELLMUSCLE_EXAMPLE_TIMEOUT 1200)
    set(SHELLMUSCLE_SLOW_EXAMPLE_TIMEOUT 3000)
endif()
