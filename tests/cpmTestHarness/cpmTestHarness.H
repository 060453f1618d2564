/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Namespace
    Foam::cpm::test

Description
    The PASS/FAIL harness of the C++ tests (tests/testX/testX.C). A check
    prints one line,
        PASS: <what> (<figures>)
        FAIL: <what> (<figures>)
    flushed at once, so that tests/runTests (which counts these lines and
    reads the exit status) still sees every check made before a crash.
    The failures are counted; the test returns exitStatus() (or summary())
    from main: 1 if any check failed, else 0.

    The figures are the measured values the check compared, formatted with
    fmt() (printf style, up to four numbers, each passed as a double: labels
    print with %g) or figs() (stream style, 4 significant digits, any
    arguments with an operator<< for std::ostream).

    Header only; a test includes it once, from its main file.

Usage
    In tests/<name>/Make/options:
    \verbatim
    EXE_INC = ... -I$(CPM_PROJECT_DIR)/tests/cpmTestHarness
    \endverbatim

    In tests/<name>/<name>.C:
    \verbatim
    #include "cpmTestHarness.H"

    using namespace Foam::cpm::test;

    check(err < 1e-9, "3D: gradient exact", fmt("max rel err %.2e", err));
    check(n == nExpected, "rows", figs("n ", n, ", expected ", nExpected));
    ...
    return exitStatus();    // or: return summary("testName");
    \endverbatim

    summary("testName") prints the line "testName: <N> failed" first.

SourceFiles
    cpmTestHarness.H

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmTestHarness_H
#define cpm_cpmTestHarness_H

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace test
{

namespace detail
{
    //- The number of failed checks (one counter per executable)
    inline int& failures()
    {
        static int n = 0;
        return n;
    }
} // End namespace detail


//- Print "PASS: what (figures)" or "FAIL: what (figures)", count a failure.
//  Returns ok.
inline bool check
(
    const bool ok,
    const std::string& what,
    const std::string& figures
)
{
    std::printf
    (
        "%s: %s (%s)\n",
        ok ? "PASS" : "FAIL",
        what.c_str(),
        figures.c_str()
    );
    std::fflush(stdout);
    if (!ok)
    {
        ++detail::failures();
    }
    return ok;
}


//- The number of failed checks so far
inline int nFailed()
{
    return detail::failures();
}


//- The exit status of the test: 1 if any check failed, else 0
inline int exitStatus()
{
    return detail::failures() ? 1 : 0;
}


//- Print "<name>: <N> failed" and return exitStatus()
inline int summary(const std::string& name)
{
    std::printf("%s: %d failed\n", name.c_str(), detail::failures());
    std::fflush(stdout);
    return exitStatus();
}


//- printf-style figures. The numbers are doubles (integers convert), so
//  print them with %g / %e / %f; unused ones are ignored.
inline std::string fmt
(
    const char* format,
    const double a = 0,
    const double b = 0,
    const double c = 0,
    const double d = 0
)
{
    const int n = std::snprintf(nullptr, 0, format, a, b, c, d);
    if (n <= 0)
    {
        return std::string();
    }
    std::vector<char> buf(n + 1);
    std::snprintf(buf.data(), buf.size(), format, a, b, c, d);
    return std::string(buf.data(), n);
}


//- Stream-style figures: the arguments written one after the other to a
//  std::ostringstream with 4 significant digits
template<class... Args>
inline std::string figs(Args&&... args)
{
    std::ostringstream os;
    os.precision(4);
    using expand = int[];
    (void)expand{0, (os << args, 0)...};
    return os.str();
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace test
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
