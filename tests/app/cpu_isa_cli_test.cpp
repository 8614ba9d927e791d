// HLS4PC_MAX_CPU_ISA (util/cpu_isa.hpp): an unknown value is refused with exit code 2 and a
// message naming the variable, the value and the values expected; a known one runs.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "support/run_cli.hpp"

TEST_CASE("HLS4PC_MAX_CPU_ISA: an unknown ISA is refused by name, a known one runs", "[app][cpu_isa]") {
    ::setenv("HLS4PC_MAX_CPU_ISA", "avx9000", 1);
    const auto bad = testsupport::run_cli("run --functional --limit 2");
    ::setenv("HLS4PC_MAX_CPU_ISA", "avx2", 1);
    const auto good = testsupport::run_cli("run --functional --limit 2");
    ::unsetenv("HLS4PC_MAX_CPU_ISA");
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.err, Catch::Contains("HLS4PC_MAX_CPU_ISA") && Catch::Contains("'avx9000'") &&
                            Catch::Contains("expected avx2, avx512_vnni or none"));
    CHECK(good.exit_code == 0);
    CHECK_THAT(good.out, Catch::Contains("accuracy"));
}
