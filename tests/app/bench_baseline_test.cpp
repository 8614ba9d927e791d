// bench/blas_probe.py, which tells bench-throughput the BLAS torch runs on (it prints no ratio
// against the reference BLAS, issue 18): runs tests/python/test_blas_probe.py with Debian's
// /usr/bin/python3 and asserts that it passes. Needs no torch.
// bench/pytorch_pointmlp_lite.py, the baseline itself: runs tests/python/test_pytorch_baseline.py
// (both forms measured, the two forms one function, a reference BLAS named); skipped (with a
// warning) when that interpreter has no torch.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "support/paths.hpp"

TEST_CASE("bench baseline: blas_probe names the BLAS from a process's maps (tests/python/test_blas_probe.py)",
          "[app][python]") {
    const std::string python = "/usr/bin/python3";
    if (!std::filesystem::exists(python)) {
        WARN("skipped: no " << python);
        return;
    }
    const auto script = std::filesystem::path(HLS4PC_SOURCE_DIR) / "tests" / "python" / "test_blas_probe.py";
    REQUIRE(std::filesystem::exists(script));
    const auto log = testsupport::scratch_dir("blas-probe") / "test_blas_probe.log";
    const int raw = std::system((python + " '" + script.string() + "' >'" + log.string() + "' 2>&1").c_str());
    std::ifstream in(log);
    std::stringstream out;
    out << in.rdbuf();
    INFO(out.str());
    CHECK(out.str().find(" passed, 0 failed") != std::string::npos);
    REQUIRE((raw != -1 && WIFEXITED(raw) && WEXITSTATUS(raw) == 0));
    std::filesystem::remove_all(log.parent_path());
}

TEST_CASE("bench baseline: both PyTorch forms are measured and agree (tests/python/test_pytorch_baseline.py)",
          "[app][python]") {
    const std::string python = "/usr/bin/python3";
    if (!std::filesystem::exists(python) || std::system((python + " -c 'import torch' >/dev/null 2>&1").c_str()) != 0) {
        WARN("skipped: " << python << " with torch (python3-torch) is not available");
        return;
    }
    const auto script = std::filesystem::path(HLS4PC_SOURCE_DIR) / "tests" / "python" / "test_pytorch_baseline.py";
    REQUIRE(std::filesystem::exists(script));
    const auto log = testsupport::scratch_dir("pytorch-baseline") / "test_pytorch_baseline.log";
    const int raw = std::system((python + " '" + script.string() + "' >'" + log.string() + "' 2>&1").c_str());
    std::ifstream in(log);
    std::stringstream out;
    out << in.rdbuf();
    INFO(out.str());
    CHECK(out.str().find(" passed, 0 failed") != std::string::npos);
    REQUIRE((raw != -1 && WIFEXITED(raw) && WEXITSTATUS(raw) == 0));
    std::filesystem::remove_all(log.parent_path());
}
