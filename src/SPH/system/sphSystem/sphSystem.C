#include "sphSystem.H"
#include "sphSystemD.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::sphSystem::sphSystem(Time& runTime)
:
    runTime_(runTime),
    dict_
    (
        IOobject
        (
            "sphProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    )
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::sphSystem> Foam::SPH::sphSystem::New(Time& runTime)
{
    IOdictionary dict
    (
        IOobject
        (
            "sphProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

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
