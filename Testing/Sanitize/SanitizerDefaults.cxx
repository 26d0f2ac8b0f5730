// Default options of AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer for the
// sanitized test executables (SONICVOLUME_SANITIZE=ON). The runtimes call these weak hooks at
// start-up; a variable in the environment (ASAN_OPTIONS, ...) is parsed after them and wins.
//
//  - detect_leaks stays on: leaks inside third-party libraries are suppressed by name in
//    lsan.supp (one entry per library, each with the reason), not by turning LSan off.
//  - halt_on_error / abort_on_error / exitcode: the first report fails the test.
//  - UBSan prints the stack of every report (the project compiles with
//    -fno-sanitize-recover=undefined, so a report also ends the process).
extern "C"
{
  const char* __asan_default_options()
  {
    return "detect_leaks=1:halt_on_error=1:abort_on_error=0:exitcode=86:"
           "strict_string_checks=1:detect_stack_use_after_return=1:"
           "check_initialization_order=1:strict_init_order=1:detect_invalid_pointer_pairs=0";
  }

  const char* __lsan_default_options()
  {
    return "suppressions=" SONICVOLUME_LSAN_SUPPRESSIONS ":print_suppressions=0:exitcode=87";
  }

  const char* __ubsan_default_options()
  {
    return "print_stacktrace=1:halt_on_error=1:exitcode=88";
  }
}
