/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataActiveSet

Description
    The faces in contact, with hysteresis: a face enters when its gap turns
    negative and leaves only after its gap has exceeded releaseTolerance*h
    for releaseIterations outer iterations in a row.  Without it the active
    set cycles at a contact edge: a face released by a small positive gap is
    pushed back in by the neighbours' pressure, and again.

SourceFiles
    nagataActiveSet.C

\*---------------------------------------------------------------------------*/

#ifndef nagataActiveSet_H
#define nagataActiveSet_H

#include "labelField.H"
#include "scalarField.H"
#include "fvPatchFieldMapper.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class nagataActiveSet Declaration
\*---------------------------------------------------------------------------*/

class nagataActiveSet
{
    // Private Data

        //- 1: in contact (a patch field, written and mapped)
        labelField active_;

        //- Outer iterations in a row a face has been open (not written)
        labelList openCount_;


public:

    // Constructors

        explicit nagataActiveSet(const label n)
        :
            active_(n, 0),
            openCount_(n, 0)
        {}

        //- Mapped (the open counts start again)
        nagataActiveSet(const nagataActiveSet& s, const fvPatchFieldMapper& m)
        :
            active_(s.active_, m),
            openCount_(active_.size(), 0)
        {}


    // Member Functions

        //- 1 where a face is in contact
        const labelField& active() const
        {
            return active_;
        }

        bool operator[](const label i) const
        {
            return active_[i];
        }

        //- Set from a written field (0 or 1)
        void set(const scalarField& active);

        //- One outer iteration's gaps: enter at gap < 0, leave after
        //- releaseIterations iterations in a row with gap > tol*h
        void update
        (
            const scalarField& gap,
            const scalarField& h,
            const scalar tol,
            const label releaseIterations
        );

        void autoMap(const fvPatchFieldMapper& m);

        void rmap(const nagataActiveSet& s, const labelList& addr);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
