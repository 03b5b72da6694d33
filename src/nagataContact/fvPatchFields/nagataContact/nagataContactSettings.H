/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataContactSettings

Description
    The keywords of the nagataContact condition, read and checked once
    (choices through OpenFOAM's Enum, numbers through nagataKeywords, whose
    errors name the keyword, the value and the allowed range) and written
    back from the members: a restart file lists every setting the run used,
    defaults included.

    The surface keywords (surface, surfaceModel, pointNormals, featureAngle,
    flipNormals) are read by nagataRigidSurface::readConfig; the contact
    scheme's name is checked by nagataContactScheme::New, which also gives
    relaxationFactor's default.

SourceFiles
    nagataContactSettings.C

\*---------------------------------------------------------------------------*/

#ifndef nagataContactSettings_H
#define nagataContactSettings_H

#include "dictionary.H"
#include "Enum.H"
#include "Switch.H"
#include "nagata/nagata.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class nagataContactSettings Declaration
\*---------------------------------------------------------------------------*/

class nagataContactSettings
{
public:

    //- Where the gap is measured on the body (evaluateAt)
    enum class evaluation { faces, points, surface, surfaceMean };

    static const Enum<evaluation> evaluationNames;


    // Public Data

        //- The tool's surface file (under constant/triSurface)
        fileName surface;

        //- Its build settings
        ng_surface_config surfaceConfig;

        //- k = penaltyScale (2mu+lambda)/h
        scalar penaltyScale = 10;

        //- kt = min(k, tangentialPenaltyScale (2mu+lambda)/h)
        scalar tangentialPenaltyScale = 10;

        //- Absolute k [Pa/m]; <= 0: not given (penaltyScale is used)
        scalar penaltyFactor = -1;

        //- Coulomb coefficient
        scalar frictionCoeff = 0;

        //- The contact scheme's name
        word contactScheme = "implicit";

        //- Initial under-relaxation factor of each time step
        scalar relaxationFactor = 0.5;

        evaluation evaluateAt = evaluation::surface;

        //- [m]; <= 0: automatic
        scalar searchRadius = -1;

        //- gap/h above which an active face may open
        scalar releaseTolerance = 1e-3;

        //- A step that stops with its contact force an estimated more than
        //- this fraction from converged is warned about (once a run)
        scalar forceTolerance = 1e-4;

        //- Outer iterations a face must stay open to leave the active set
        label releaseIterations = 10;

        bool trimSolverPerformance = true;

        //- The tool's solidBodyMotionFunction dictionary (empty: at rest)
        dictionary surfaceMotion;


    // Constructors

        nagataContactSettings();


    // Member Functions

        //- Read and check the keywords of a patch's dictionary; the
        //- scheme's name and relaxationFactor's default as selected
        void read
        (
            const dictionary& dict,
            const word& patchName,
            const word& scheme,
            const scalar defaultRelaxation
        );

        //- Friction on
        bool frictional() const
        {
            return frictionCoeff > 0;
        }

        //- The surface keywords, as nagataRigidSurface::New takes them
        //- (named as the patch's dictionary, for its errors)
        const dictionary& surfaceDict() const
        {
            return surfaceDict_;
        }

        //- Write every keyword, from the members
        void write(Ostream& os) const;


private:

        dictionary surfaceDict_;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
