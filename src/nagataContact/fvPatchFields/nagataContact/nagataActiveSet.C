/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataActiveSet.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::nagataActiveSet::set(const scalarField& active)
{
    forAll(active, i)
    {
        active_[i] = active[i] != 0;
    }
}


void Foam::nagataActiveSet::update
(
    const scalarField& gap,
    const scalarField& h,
    const scalar tol,
    const label releaseIterations
)
{
    forAll(gap, i)
    {
        if (gap[i] < 0)
        {
            active_[i] = 1;
            openCount_[i] = 0;
        }
        else if (active_[i])
        {
            if (gap[i] > tol*h[i])
            {
                if (++openCount_[i] >= releaseIterations)
                {
                    active_[i] = 0;
                    openCount_[i] = 0;
                }
            }
            else
            {
                openCount_[i] = 0;
            }
        }
    }
}


void Foam::nagataActiveSet::autoMap(const fvPatchFieldMapper& m)
{
    active_.autoMap(m);
    openCount_.setSize(active_.size());
    openCount_ = 0;
}


void Foam::nagataActiveSet::rmap
(
    const nagataActiveSet& s,
    const labelList& addr
)
{
    active_.rmap(s.active_, addr);
    openCount_.setSize(active_.size());
    openCount_ = 0;
}


// ************************************************************************* //
