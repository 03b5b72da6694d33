/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::andersonAcceleration

Description
    Anderson acceleration (Anderson 1965; Walker and Ni 2011, SIAM J Numer
    Anal 49:1715) of a fixed-point iteration x -> G(x): here one segregated
    outer iteration of finiteStrainDisplacementFoam, x the cells' D before
    the solve and G(x) the solve's D.

    With f_i = G(x_i) - x_i and the differences of the last m iterations
        dF = [f_{i+1} - f_i],   dG = [G(x_{i+1}) - G(x_i)],
    the next iterate is
        x_{k+1} = G(x_k) - dG gamma,   gamma = argmin |f_k - dF gamma|,
    the least-squares problem solved by modified Gram-Schmidt QR of dF (dot
    products summed over processors).  |f| is measured on the cells' D
    only: the state's other lists (face values, a condition's coefficients
    and tractions, in other units) follow the same combination.  A column whose part orthogonal to the
    newer ones is below 1e-10 of its length adds nothing and is dropped.
    For a linear G this is GMRES on the fixed point (Walker and Ni): it
    removes the slowest modes of the segregated iteration, which the
    explicit cross-component coupling and the explicit traction conditions
    make converge slowly.

    Mixing starts once m differences are held: until then, and after each
    restart, x_{k+1} = G(x_k), the segregated loop.  The history is dropped
    at each time step (a new load increment) and, as a restart, whenever a
    condition switches a discrete state (contact's active set, a face's
    stick or slip: outerIterationState), since the map then changed.
    Mixing from the first difference after a switch, the frictional
    rubberIndentation fell into stick/slip limit cycles in some steps
    (20000 outer iterations); waiting for m differences, none.

SourceFiles
    andersonAcceleration.C

\*---------------------------------------------------------------------------*/

#ifndef andersonAcceleration_H
#define andersonAcceleration_H

#include "volFields.H"
#include "PtrList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class andersonAcceleration Declaration
\*---------------------------------------------------------------------------*/

class andersonAcceleration
{
    // Private Data

        //- The most differences kept (m)
        label depth_;

        //- The differences, oldest first
        PtrList<vectorField> dF_;
        PtrList<vectorField> dG_;

        //- The last iterate's residual f and image G
        vectorField fOld_;
        vectorField gOld_;
        bool haveOld_ = false;

        //- Restarts since the last newStep
        label restarts_ = 0;


    // Private Member Functions

        //- Append the newest differences, dropping the oldest beyond depth_
        void push(const vectorField& f, const vectorField& g);

        //- gamma of min |f - dF gamma| by modified Gram-Schmidt; columns
        //  dropped are given gamma 0
        scalarList leastSquares(const vectorField& f, const label nMeasured);


public:

    // Constructors

        explicit andersonAcceleration(const label depth);


    // Member Functions

        //- Forget the history
        void reset();

        //- Forget the history of a map that changed, counted
        void restart();

        //- A new time step: no history, no restarts counted
        void newStep()
        {
            reset();
            restarts_ = 0;
        }

        label restarts() const
        {
            return restarts_;
        }

        //- The next iterate, in place of g: x is the iterate G was
        //  evaluated at, g = G(x); the residual measured on the first
        //  nMeasured values (D's), the rest mixed alike; only the
        //  components of solved (1, else 0: a 2D mesh's empty direction,
        //  which no equation corrects) are mixed
        void mix
        (
            const vectorField& x,
            vectorField& g,
            const label nMeasured,
            const vector& solved
        );

        void setDepth(const label depth);


    // The iterate of the outer loop

        //- The state the next outer iteration starts from, one list: D's
        //  values in the cells and on the faces of its non-coupled patches,
        //  then those patches' coefficients (a fixed gradient; a
        //  direction-mixed reference value and gradient) and what a
        //  condition carries (outerIterationState)
        static tmp<vectorField> state(const volVectorField& D);

        //- How many of the state's values are D's (cells and the
        //  non-coupled patches' faces), first in the state: |f| is measured
        //  on them
        static label measured(const volVectorField& D);

        //- Whether a condition switched a discrete state in its last
        //  update (outerIterationState): the history is then dropped
        static bool switched(const volVectorField& D);

        //- Set D to the state x: the cells, the coupled patches evaluated
        //  from them with no condition's update re-run (each patch marked
        //  updated), the other patches' face values assigned
        static void setState(volVectorField& D, const vectorField& x);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
