# ROUGHCOOL_SANITIZE: build everything with AddressSanitizer and UndefinedBehaviorSanitizer, stopping at the
# first report (no recovery), so that a test that triggers one fails.
option(ROUGHCOOL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (GCC or Clang)" OFF)
set(roughcool_sanitize_flags -fsanitize=address -fsanitize=undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# ROUGHCOOL_FUZZ: the libFuzzer targets of tests/fuzz (Clang only). Everything is built with the sanitizers and
# libFuzzer's coverage instrumentation; the fuzz programs link libFuzzer's main.
option(ROUGHCOOL_FUZZ "Build the libFuzzer targets (Clang; implies ROUGHCOOL_SANITIZE)" OFF)

if(ROUGHCOOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROUGHCOOL_FUZZ needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(ROUGHCOOL_SANITIZE OR ROUGHCOOL_FUZZ)
  set(roughcool_sanitized ON)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "ROUGHCOOL_SANITIZE needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(${roughcool_sanitize_flags})
  add_link_options(${roughcool_sanitize_flags})
endif()

# roughcool_export_sanitize(TARGETS...): a program linking an installed sanitized library needs the sanitizer
# runtimes, so the exported targets carry the flags (only in the installed package: the build tree has them
# globally).
function(roughcool_export_sanitize)
  if(NOT roughcool_sanitized)
    return()
  endif()
  foreach(target IN LISTS ARGN)
    target_compile_options(${target} INTERFACE "$<INSTALL_INTERFACE:${roughcool_sanitize_flags}>")
    target_link_options(${target} INTERFACE "$<INSTALL_INTERFACE:${roughcool_sanitize_flags}>")
  endforeach()
endfunction()
