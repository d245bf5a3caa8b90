# The fuzzing configuration (-DSTATIC_FRICTION_FUZZ=ON with clang, scripts/fuzz_smoke.sh): every
# C and C++ source of the build is compiled with AddressSanitizer, UndefinedBehaviorSanitizer
# (any report aborts) and libFuzzer's coverage instrumentation, so the libraries under test are
# instrumented, not only the fuzz targets. Included before the libraries are defined.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STATIC_FRICTION_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
set(_fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link
                -fno-omit-frame-pointer -g)
add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:${_fuzz_flags}>")
add_link_options(-fsanitize=address,undefined)
