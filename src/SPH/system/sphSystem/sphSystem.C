// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphSystem.H"
#include "sphSettings.H"
#include "sphSystemD.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(sphSystem, 0);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::sphSystem::sphSystem(Time& runTime)
:
    regIOobject
    (
        IOobject
        (
            sphSystem::typeName,
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        )
    ),
    runTime_(runTime),
    dict_(sphSettings::propertiesIO(runTime, true))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::SPH::sphSystem& Foam::SPH::sphSystem::lookup
(
    const Time& runTime,
    const word& who
)
{
    const sphSystem* ptr =
        runTime.cfindObject<sphSystem>(sphSystem::typeName);
    if (!ptr)
    {
        FatalErrorInFunction
            << who << ": no SPH system '" << sphSystem::typeName
            << "' in the registry of " << runTime.path() << nl
            << "    The SPH function objects run inside sphFoam only."
            << exit(FatalError);
    }
    return *ptr;
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::sphSystem> Foam::SPH::sphSystem::New(Time& runTime)
{
    // Numbers out of range (1e999) are reported before OpenFOAM's reader
    // traps them as SIGFPE
    {
        dictionary pre;
        dictionaryCheck::preRead
        (
            runTime.globalPath()/runTime.constant()/"sphProperties", pre
        );
    }

    IOdictionary dict(sphSettings::propertiesIO(runTime));

    const label dim = dict.get<label>("dimension");

    if (dim == 2)
    {
        return autoPtr<sphSystem>(new sphSystemD<2>(runTime));
    }
    if (dim == 3)
    {
        return autoPtr<sphSystem>(new sphSystemD<3>(runTime));
    }

    FatalIOErrorInFunction(dict)
        << "Entry 'dimension' must be 2 or 3, found " << dim
        << exit(FatalIOError);

    return nullptr;
}
