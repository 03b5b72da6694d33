/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataRelaxation.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::scalar Foam::nagataRelaxation::relaxationNoise = 1e-3;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::nagataRelaxation::watch(scalar dF, scalar F, const scalar floor)
{
    reduce(dF, sumOp<scalar>());
    reduce(F, sumOp<scalar>());
    if
    (
        dF*forceChange_ < 0 && mag(dF) > mag(forceChange_)
     && mag(dF) > relaxationNoise*F
    )
    {
        omega_ = max(0.5*omega_, floor);
    }
    forceChange_ = dF;
}


// ************************************************************************* //
