/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::solidMaterial

Description
    The solid's material, registered on the mesh as "solidMaterial" and
    read once, for the solver, its tractionDisplacement and the
    nagataContact condition:
    - rho, and Lame's mu and lambda and the D equation's implicit stiffness
      K = 2 mu + lambda, per density (E divided by rho, as
      solidDisplacementFoam), lambda switched by planeStress;
    - the formulation: small strain, with the registered stress sigmaD, or
      total Lagrangian finite strain, with PD and gradD;
    - finiteStrainDisplacementFoam's material law (solidMaterialLaw,
      selected by `model`);
    - on a patch: the traction n.S of the stress in divergence form S
      (sigmaD, less the thermal stress when thermalStress is on; or PD), the
      explicit traction n.S - K snGrad(D), and at finite strain F and the
      Nanson factor da/dA.

    finiteStrainDisplacementFoam constructs it from the case's files.  Under
    the stock solidDisplacementFoam, lookup() builds it on first use from
    the fields that solver registers (mechanicalProperties, rho, E as rho
    times the per-density modulus, nu, sigmaD), with the same arithmetic.

Usage
    constant/mechanicalProperties:
    \table
        Property    | Description                                | Required | Default
        rho         | { type uniform; value v; } or { type field; } (0/rho) | yes |
        E           | Young's modulus, as rho [Pa]               | yes      |
        nu          | Poisson's ratio, as rho                    | yes      |
        planeStress | plane stress (2D); linearElastic only      | yes      |
        model       | linearElastic, neoHookean or neoHookeanIsochoric (solidMaterialLaw) | no | linearElastic
    \endtable

SourceFiles
    solidMaterial.C

\*---------------------------------------------------------------------------*/

#ifndef solidMaterial_H
#define solidMaterial_H

#include "solidMaterialLaw.H"
#include "regIOobject.H"
#include "IOdictionary.H"
#include "fvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class solidMaterial Declaration
\*---------------------------------------------------------------------------*/

class solidMaterial
:
    public regIOobject
{
public:

    //- How the solver's equation of D is written
    using formulation = solidFormulation;


private:

    // Private Data

        //- Read here (finiteStrainDisplacementFoam), else null
        autoPtr<IOdictionary> dictPtr_;
        autoPtr<volScalarField> rhoPtr_;
        autoPtr<volScalarField> rhoEPtr_;
        autoPtr<volScalarField> nuPtr_;

        //- The mechanical properties, read here or registered by the solver
        const IOdictionary& dict_;
        const volScalarField& rho_;
        const volScalarField& rhoE_;
        const volScalarField& nu_;
        const bool planeStress_;

        //- Per density
        const volScalarField E_;
        const volScalarField mu_;
        const volScalarField lambda_;
        const volScalarField K_;

        //- finiteStrainDisplacementFoam's law, else null
        autoPtr<solidMaterialLaw> law_;

        formulation formulation_;


    // Private Member Functions

        //- From the mesh and, when D is given, the case's files and the law
        solidMaterial(const fvMesh& mesh, const volVectorField* D);

        //- The registered property field of a dictionary entry `uniform`
        //  (value) or `field` (0/<name>); null without a dictionary
        static autoPtr<volScalarField> readProperty
        (
            const fvMesh& mesh,
            const dictionary* mechanicalProperties,
            const word& name,
            const dimensionSet& dims
        );


public:

    //- Runtime type information
    TypeName("solidMaterial");


    // Constructors

        //- finiteStrainDisplacementFoam's: read constant/mechanicalProperties
        //  (rho, E, nu, planeStress, model), register them and this, and
        //  construct the law with its stress evaluated from D
        explicit solidMaterial(const volVectorField& D);

        //- No copy
        solidMaterial(const solidMaterial&) = delete;
        void operator=(const solidMaterial&) = delete;


    // Selectors

        //- The registered material, built on first use from the stock
        //  solidDisplacementFoam's registered fields; nullptr when the solver
        //  registers neither
        static const solidMaterial* lookup(const fvMesh& mesh);

        //- The formulation of the stress registered in db: sigmaD (small
        //  strain) or PD and gradD (finite strain); neither or both is none
        static formulation find(const objectRegistry& db);


    // Member Functions

        // Access

            const dictionary& mechanicalProperties() const
            {
                return dict_;
            }

            const volScalarField& rho() const
            {
                return rho_;
            }

            bool planeStress() const
            {
                return planeStress_;
            }

            const volScalarField& mu() const
            {
                return mu_;
            }

            const volScalarField& lambda() const
            {
                return lambda_;
            }

            //- The implicit stiffness 2 mu + lambda, per density
            const volScalarField& K() const
            {
                return K_;
            }

            formulation form() const
            {
                return formulation_;
            }

            //- The law (finiteStrainDisplacementFoam's); FatalError without
            solidMaterialLaw& law();


        // Patch quantities, per density

            //- The traction n.S of the stress in divergence form
            tmp<vectorField> stressTraction(const fvPatch& patch) const;

            //- The explicit part of field's boundary traction,
            //  n.S - K snGrad(field), the plain snGrad of the face values
            tmp<vectorField> explicitTraction
            (
                const fvPatchVectorField& field
            ) const;

            //- The deformation gradient F = I + gradD^T at the faces, from
            //  the registered gradD (finite strain)
            tmp<tensorField> deformationGradient(const fvPatch& patch) const;

            //- Nanson's da/dA = J |F^-T N| of the faces, deformed over
            //  undeformed area (finite strain)
            tmp<scalarField> nansonFactor(const fvPatch& patch) const;


        //- Nothing to write
        bool writeData(Ostream&) const
        {
            return true;
        }


    // Templates

        //- Shear modulus E/(2 (1 + nu)) (volScalarField or scalarField)
        template<class FieldType>
        static tmp<FieldType> shearModulus
        (
            const FieldType& E,
            const FieldType& nu
        )
        {
            return E/(2.0*(1.0 + nu));
        }

        //- Lame's lambda, nu E/((1 + nu)(1 - 2 nu)), or in plane stress
        //- nu E/((1 + nu)(1 - nu))
        template<class FieldType>
        static tmp<FieldType> lameLambda
        (
            const FieldType& E,
            const FieldType& nu,
            const bool planeStress
        )
        {
            return
                planeStress
              ? tmp<FieldType>(nu*E/((1.0 + nu)*(1.0 - nu)))
              : tmp<FieldType>(nu*E/((1.0 + nu)*(1.0 - 2.0*nu)));
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
