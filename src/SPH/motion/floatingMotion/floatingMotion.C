// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "floatingMotion.H"
#include "IFstream.H"
#include "messageStream.H"
#include "addToRunTimeSelectionTable.H"
#include <Eigen/Eigenvalues>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace bodyMotions
{
    defineTypeNameAndDebug(floating, 0);
    addToRunTimeSelectionTable(bodyMotion, floating, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Dictionary entries made at full precision (dictionary::add writes its
//  value at the default precision, writePrecision: a state rounded to it
//  would not restart exactly)
class fullPrecision
{
    const unsigned precision_;

public:

    fullPrecision()
    :
        precision_(Foam::IOstream::defaultPrecision(17))
    {}

    ~fullPrecision()
    {
        Foam::IOstream::defaultPrecision(precision_);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::bodyMotions::floating::floating
(
    const word& name,
    const dictionary& dict,
    const label dim
)
:
    bodyMotion(name, dict, dim),
    coeffs_(dict),
    Q0_(tensor::I),
    alpha_(Zero),
    dt_(0),
    restarted_(false)
{
    const bool hasDensity = dict.found("density");
    if (hasDensity == dict.found("mass"))
    {
        FatalIOErrorInFunction(dict)
            << "The floating body '" << name << "' needs exactly one of"
            << " 'density' [kg/m^3] and 'mass' [kg" << (dim == 2 ? "/m" : "")
            << "]" << exit(FatalIOError);
    }
    const word key(hasDensity ? "density" : "mass");
    const scalar value = dict.get<scalar>(key);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' of the floating body '" << name
            << "' must be positive, found " << value << exit(FatalIOError);
    }
    if (dict.found("momentOfInertia"))
    {
        const vector I(dict.get<vector>("momentOfInertia"));
        if (!(cmptMin(I) > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'momentOfInertia' of the floating body '" << name
                << "' must be positive, found " << I << exit(FatalIOError);
        }
    }
    if (!coeffs_.found("solver"))
    {
        dictionary solver;
        solver.add("type", word("symplectic"));
        coeffs_.add("solver", solver);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::bodyMotions::floating::start
(
    const Time& runTime,
    const List<point>& points,
    const scalar particleVolume,
    const scalar dx
)
{
    // A restart: the constants and the state sphFoam wrote
    const fileName stateFile
    (
        runTime.path()/runTime.timeName()/"uniform"/"sphBodies"
    );
    dictionary stateDict;
    if (isFile(stateFile))
    {
        IFstream is(stateFile);
        const dictionary all(is);
        if (all.found(name_))
        {
            stateDict = all.subDict(name_);
            for (const char* k : {"mass", "centreOfMass", "momentOfInertia"})
            {
                coeffs_.set(k, stateDict.lookup(k));
            }
            coeffs_.set("orientation", stateDict.lookup("initialOrientation"));
            alpha_ = stateDict.get<vector>("angularAcceleration");
            restarted_ = true;
            Info<< "Floating body " << name_ << ": state read from "
                << stateFile << endl;
        }
    }

    if (!stateDict.found("centreOfRotation"))
    {
        // Mass properties from the particles of the start time
        const label n = points.size();
        const scalar mp =
            dict_.found("density")
          ? dict_.get<scalar>("density")*particleVolume
          : dict_.get<scalar>("mass")/n;
        const scalar M = mp*n;
        point c(Zero);
        for (const point& p : points) c += p;
        c /= n;
        if (dict_.found("centreOfMass")) c = dict_.get<point>("centreOfMass");
        // Each particle a square (cube) of side dx: m dx^2/6 about any axis
        // through its centre
        symmTensor J(Zero);
        for (const point& p : points)
        {
            vector r(p - c);
            if (dim_ == 2) r.z() = 0;
            J += mp*(magSqr(r)*symmTensor::I - sqr(r));
        }
        J += (M*sqr(dx)/6)*symmTensor::I;
        if (dim_ == 2)
        {
            // Per unit depth: only Izz acts; the others are set to it
            J = symmTensor(J.zz(), 0, 0, J.zz(), 0, J.zz());
        }
        const fullPrecision exact;
        coeffs_.set("mass", M);
        coeffs_.set("centreOfMass", c);
        if (!dict_.found("momentOfInertia"))
        {
            // The principal moments and axes: orientation Q0 has the axes
            // as its columns (global = Q0 & body), J = Q0 diag(I) Q0^T
            if (dict_.found("orientation"))
            {
                FatalIOErrorInFunction(dict_)
                    << "The floating body '" << name_ << "' gives"
                    << " 'orientation' without 'momentOfInertia': the"
                    << " principal axes computed from the particles would"
                    << " replace it; give both or neither"
                    << exit(FatalIOError);
            }
            tensor Q(tensor::I);
            vector I(J.xx(), J.yy(), J.zz());
            const scalar offDiag =
                max(max(mag(J.xy()), mag(J.xz())), mag(J.yz()));
            if (offDiag > 1e-12*cmptMax(diag(J)))
            {
                Eigen::Matrix3d A;
                A << J.xx(), J.xy(), J.xz(),
                     J.xy(), J.yy(), J.yz(),
                     J.xz(), J.yz(), J.zz();
                const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A);
                Eigen::Matrix3d E(es.eigenvectors());
                if (E.determinant() < 0) E.col(2) *= -1;
                for (int r = 0; r < 3; ++r)
                {
                    I[r] = es.eigenvalues()(r);
                    for (int k = 0; k < 3; ++k) Q(r, k) = E(r, k);
                }
                coeffs_.set("orientation", Q);
                Info<< "Floating body " << name_ << ": inertia tensor "
                    << J << " about the centre of mass, principal axes "
                    << "(columns of) " << Q << endl;
            }
            coeffs_.set("momentOfInertia", I);
        }
        Info<< "Floating body " << name_ << ": " << n << " particles, mass "
            << M << ", centre of mass " << c << ", moment of inertia "
            << coeffs_.get<vector>("momentOfInertia") << endl;
    }

    Q0_ = coeffs_.getOrDefault<tensor>("orientation", tensor::I);
    // At the first start the state is that of the constants (at rest at
    // the centre of mass), as OpenFOAM's sixDoF motion solver does
    motion_.reset
    (
        new sixDoFRigidBodyMotion
        (
            coeffs_,
            stateDict.found("centreOfRotation") ? stateDict : coeffs_,
            runTime
        )
    );
}


Foam::SPH::bodyMotion::rigidState
Foam::SPH::bodyMotions::floating::state
(
    const scalar,
    const scalar,
    const scalar
) const
{
    // x = transform(X) = c_m + R (X - c_m0), about the centre of mass
    const sixDoFRigidBodyMotion& m = current();
    rigidState s;
    s.origin = m.initialCentreOfMass();
    s.d = m.centreOfMass() - s.origin;
    s.R = m.orientation() & Q0_.T();
    s.v = m.velocity(m.centreOfMass());
    s.a = m.state().a();
    s.omega = m.omega();
    s.alpha = alpha_;
    return s;
}


Foam::scalar Foam::SPH::bodyMotions::floating::mass() const
{
    return motion_->mass();
}


Foam::point Foam::SPH::bodyMotions::floating::centreOfRotation() const
{
    return current().centreOfRotation();
}


void Foam::SPH::bodyMotions::floating::predict(const scalar dt)
{
    // A new motion from the current state (not a copy: a copied motion's
    // solver would still advance the original), quietly (no solver
    // selection message per step).  The solver's first half kick and drift
    // use the state of the start only (the force given is the start's: the
    // velocity estimate of the evaluation, v + dt a)
    dictionary current;
    {
        const fullPrecision exact;
        motion_->state().write(current);
    }
    const int level = messageStream::level;
    messageStream::level = 0;
    predicted_.reset(new sixDoFRigidBodyMotion(coeffs_, current, motion_->time()));
    messageStream::level = level;
    const sixDoFRigidBodyMotionState& s = motion_->state();
    predicted_->newTime();
    predicted_->update
    (
        true, motion_->mass()*s.a(), motion_->orientation() & s.tau(), dt, dt
    );
    dt_ = dt;
}


void Foam::SPH::bodyMotions::floating::correct
(
    const vector& force,
    const vector& moment,
    const scalar dt
)
{
    const vector omega0(motion_->omega());
    motion_->newTime();
    // deltaT0 = dt: the first half kick of the step with its own dt, as
    // the fluid's kick-drift-kick
    motion_->update(true, force, moment, dt, dt);
    predicted_.clear();
    alpha_ = dt > 0 ? (motion_->omega() - omega0)/dt : vector::zero;
}


void Foam::SPH::bodyMotions::floating::writeState(dictionary& dict) const
{
    const fullPrecision exact;
    dictionary d;
    d.add("mass", motion_->mass());
    d.add("centreOfMass", motion_->initialCentreOfMass());
    const diagTensor& I = motion_->momentOfInertia();
    d.add("momentOfInertia", vector(I.xx(), I.yy(), I.zz()));
    d.add("initialOrientation", Q0_);
    d.add("angularAcceleration", alpha_);
    motion_->state().write(d);
    dict.add(name_, d);
}


Foam::wordList Foam::SPH::bodyMotions::floating::entries() const
{
    wordList e(bodyMotion::entries());
    e.append
    (
        wordList
        ({
            "density", "mass", "centreOfMass", "momentOfInertia",
            "orientation", "solver", "restraints", "constraints",
            "accelerationRelaxation", "accelerationDamping", "report",
            "contact", "velocity", "angularMomentum"
        })
    );
    return e;
}


// ************************************************************************* //
