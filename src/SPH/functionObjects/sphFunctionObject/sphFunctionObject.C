// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphFunctionObject.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphFunctionObject::sphFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    writeFile(runTime, name),
    writeAtStart_(true)
{
    // The system must exist before anything else is read
    sph();
    sphFunctionObject::read(dict);
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

const Foam::SPH::sphSystem&
Foam::functionObjects::sphFunctionObject::sph() const
{
    return SPH::sphSystem::lookup(time_, "function object '" + name() + "'");
}


Foam::point Foam::functionObjects::sphFunctionObject::planar
(
    const point& p
) const
{
    point q(p);
    if (sph().dim() == 2) q.z() = 0;
    return q;
}


void Foam::functionObjects::sphFunctionObject::writeStart()
{
    if (writeAtStart_) write();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphFunctionObject::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    writeFile::read(dict);
    writeAtStart_ = dict.getOrDefault<bool>("writeAtStart", true);
    return true;
}


// ************************************************************************* //
