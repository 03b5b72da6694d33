/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::tractionDisplacementFvPatchVectorField

Group
    grpSolidDisplacementBoundaryConditions

Description
    A prescribed traction on the displacement D of
    finiteStrainDisplacementFoam: the type name and keywords of v1912's
    solidDisplacementFoam condition, so cases run in either solver.

    The traction t - p n is in real units [Pa] and divided by rho, as the
    equation is per density.  Which traction it is depends on the stress
    the solver registers (solidMaterial, as the nagataContact condition
    finds it):
    - linearElastic: the small-strain traction, exactly v1912's condition,
      gradient = ((t - p n)/rho + K snGrad(D) - n & sigmaD)/K;
    - neoHookean: the first Piola (nominal) traction, force per undeformed
      area along the undeformed normal n (a dead load: t and p n do not
      turn or stretch with the body),
      gradient = ((t - p n)/rho + K snGrad(D) - n & PD)/K.
    K = 2 mu + lambda per density (solidMaterial).  Both are the fixed point
    n & S = (t - p n)/rho of the stress S in divergence form, reached over
    the outer iterations: K snGrad(D) is n & (K grad(D)) on the face, so
    the gradient is (t/rho - n & (S - K grad(D)))/K.

Usage
    \table
        Property  | Description                         | Required | Default
        traction  | traction vector field [Pa]          | yes      |
        pressure  | pressure field [Pa], along -n       | yes      |
        value     | initial D on the patch              | no       | patch internal field
    \endtable

    \verbatim
    right
    {
        type            tractionDisplacement;
        traction        uniform (1e4 0 0);
        pressure        uniform 0;
        value           uniform (0 0 0);
    }
    \endverbatim

SourceFiles
    tractionDisplacementFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef tractionDisplacementFvPatchVectorField_H
#define tractionDisplacementFvPatchVectorField_H

#include "fvPatchFields.H"
#include "fixedGradientFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
            Class tractionDisplacementFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class tractionDisplacementFvPatchVectorField
:
    public fixedGradientFvPatchVectorField
{
    // Private Data

        //- Traction [Pa]
        vectorField traction_;

        //- Pressure [Pa]
        scalarField pressure_;


public:

    //- Runtime type information
    TypeName("tractionDisplacement");


    // Constructors

        //- Construct from patch and internal field
        tractionDisplacementFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        tractionDisplacementFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        tractionDisplacementFvPatchVectorField
        (
            const tractionDisplacementFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        tractionDisplacementFvPatchVectorField
        (
            const tractionDisplacementFvPatchVectorField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new tractionDisplacementFvPatchVectorField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        tractionDisplacementFvPatchVectorField
        (
            const tractionDisplacementFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new tractionDisplacementFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- The traction [Pa]
        const vectorField& traction() const
        {
            return traction_;
        }

        vectorField& traction()
        {
            return traction_;
        }

        //- The pressure [Pa]
        const scalarField& pressure() const
        {
            return pressure_;
        }

        scalarField& pressure()
        {
            return pressure_;
        }

        //- Map (and resize as needed) from self given a mapping object
        virtual void autoMap(const fvPatchFieldMapper&);

        //- Reverse map the given fvPatchField onto this fvPatchField
        virtual void rmap(const fvPatchVectorField&, const labelList&);

        //- Set the gradient from the traction and the solver's stress
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
