/*---------------------------------------------------------------------------*\
Description
    Equations of state (tait, linear), selected with equationOfState::New
    from the equationOfState sub-dictionary of a fluid dictionary holding
    rho0:
      - density(pressure(rho)) = rho within 1e-12 relative for rho in
        [0.8, 1.2] rho0, and pressure(density(p)) = p within 1e-12 (p + B);
      - p(rho0) = pb and dp/drho(rho0) = c0^2 (central difference, 1e-6);
      - the vectorised correct() equals pressure() (1e-12 of p + B), for
        the gamma = 7 fast path and a general gamma;
      - an unknown type names linear and tait; neither c0 nor Ma is an
        error.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
#include "equationOfState.H"
#include "IStringStream.H"
#include "OStringStream.H"

using namespace sphTest;

namespace
{

dictionary fluidDict(const std::string& eosEntries)
{
    IStringStream is
    (
        "fluid { rho0 1000; equationOfState { " + eosEntries + " } }"
    );
    dictionary top(is);
    return top;
}

void checkEos(const std::string& entries, const double c0, const double pb)
{
    const dictionary top(fluidDict(entries));
    const dictionary& fluid = top.subDict("fluid");
    autoPtr<equationOfState> eos =
        equationOfState::New(fluid.subDict("equationOfState"));

    const double rho0 = 1000;
    EXPECT_DOUBLE_EQ(eos->rho0(), rho0);
    EXPECT_DOUBLE_EQ(eos->c0(), c0);
    const double B = rho0*c0*c0;

    // Inverse both ways
    std::vector<double> rho, p(401);
    for (int k = 0; k <= 400; ++k)
    {
        const double r = rho0*(0.8 + 0.4*k/400.0);
        rho.push_back(r);
        const double pr = eos->pressure(r);
        EXPECT_NEAR(eos->density(pr), r, 1e-12*r) << entries << " rho " << r;
        EXPECT_NEAR(eos->pressure(eos->density(pr)), pr, 1e-12*(std::abs(pr) + B))
            << entries;
    }

    // Reference state and sound speed
    EXPECT_NEAR(eos->pressure(rho0), pb, 1e-12*B) << entries;
    EXPECT_NEAR(eos->density(pb), rho0, 1e-12*rho0) << entries;
    const double e = 1e-4*rho0;
    const double dpdrho =
        (eos->pressure(rho0 + e) - eos->pressure(rho0 - e))/(2*e);
    EXPECT_NEAR(dpdrho, c0*c0, 1e-6*c0*c0) << entries;

    // Vectorised pressure
    eos->correct(rho.data(), p.data(), 0, label(rho.size()));
    for (size_t k = 0; k < rho.size(); ++k)
    {
        const double pr = eos->pressure(rho[k]);
        EXPECT_NEAR(p[k], pr, 1e-12*(std::abs(pr) + B)) << entries;
    }
}

std::string eosError(const std::string& entries)
{
    try
    {
        const dictionary top(fluidDict(entries));
        autoPtr<equationOfState> eos =
            equationOfState::New(top.subDict("fluid").subDict("equationOfState"));
        ADD_FAILURE() << "no error for " << entries;
    }
    catch (const Foam::IOerror& e)
    {
        OStringStream os;
        e.write(os);
        return os.str();
    }
    return "";
}

} // End anonymous namespace


TEST(equationOfState, taitInverts)
{
    checkEos("type tait; c0 20;", 20, 0);
    checkEos("type tait; c0 35; gamma 7; backgroundPressure 250;", 35, 250);
    checkEos("type tait; c0 15; gamma 5.5;", 15, 0);
    checkEos("type tait; c0 15; gamma 1;", 15, 0);
}


TEST(equationOfState, linearInverts)
{
    checkEos("type linear; c0 20;", 20, 0);
    checkEos("type linear; c0 42; backgroundPressure -1000;", 42, -1000);
}


TEST(equationOfState, inputErrors)
{
    const std::string msg = eosError("type murnaghan; c0 20;");
    EXPECT_NE(msg.find("murnaghan"), std::string::npos) << msg;
    EXPECT_NE(msg.find("linear"), std::string::npos) << msg;
    EXPECT_NE(msg.find("tait"), std::string::npos) << msg;

    const std::string msg2 = eosError("type tait;");
    EXPECT_NE(msg2.find("c0"), std::string::npos) << msg2;
    EXPECT_NE(msg2.find("Ma"), std::string::npos) << msg2;
}
