/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "andersonAcceleration.H"
#include "PstreamReduceOps.H"
#include "scalarMatrices.H"
#include "fixedGradientFvPatchFields.H"
#include "directionMixedFvPatchFields.H"
#include "outerIterationState.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::andersonAcceleration::andersonAcceleration(const label depth)
:
    depth_(depth)
{}


// * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * * //

void Foam::andersonAcceleration::push
(
    const vectorField& f,
    const vectorField& g
)
{
    if (haveOld_ && depth_ > 0)
    {
        if (dF_.size() == depth_)
        {
            // the oldest out: shift down
            for (label i = 1; i < depth_; ++i)
            {
                dF_.set(i - 1, dF_.set(i, nullptr).ptr());
                dG_.set(i - 1, dG_.set(i, nullptr).ptr());
            }
            dF_.resize(depth_ - 1);
            dG_.resize(depth_ - 1);
        }
        dF_.append(new vectorField(f - fOld_));
        dG_.append(new vectorField(g - gOld_));
    }
    fOld_ = f;
    gOld_ = g;
    haveOld_ = true;
}


// Modified Gram-Schmidt, newest column first so that an old column that
// the newer ones span is the one dropped: Q R = dF (kept columns),
// gamma = R^-1 Q^T f
Foam::scalarList Foam::andersonAcceleration::leastSquares
(
    const vectorField& f,
    const label nMeasured
)
{
    const label n = dF_.size();
    scalarList gamma(n, Zero);
    PtrList<vectorField> Q(n);
    scalarSquareMatrix R(n, Zero);
    DynamicList<label> cols;
    for (label j = n - 1; j >= 0; --j)
    {
        vectorField q(SubList<vector>(dF_[j], nMeasured));
        const scalar norm0 = Foam::sqrt(gSum(q & q));
        for (const label i : cols)
        {
            R(i, j) = gSum(Q[i] & q);
            q -= R(i, j)*Q[i];
        }
        const scalar norm = Foam::sqrt(gSum(q & q));
        if (norm <= 1e-10*norm0 || norm0 <= VSMALL)
        {
            continue;
        }
        R(j, j) = norm;
        Q.set(j, new vectorField(q/norm));
        cols.append(j);
    }
    // back substitution over the kept columns, oldest kept last in cols
    scalarList qf(n, Zero);
    for (const label i : cols)
    {
        qf[i] = gSum(Q[i] & SubList<vector>(f, nMeasured));
    }
    for (label c = cols.size() - 1; c >= 0; --c)
    {
        const label j = cols[c];
        scalar s = qf[j];
        for (label d = c + 1; d < cols.size(); ++d)
        {
            // columns kept after j (older) are orthogonalised against j
            s -= R(j, cols[d])*gamma[cols[d]];
        }
        gamma[j] = s/R(j, j);
    }
    return gamma;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::andersonAcceleration::reset()
{
    dF_.clear();
    dG_.clear();
    haveOld_ = false;
}


void Foam::andersonAcceleration::restart()
{
    reset();
    ++restarts_;
}


void Foam::andersonAcceleration::setDepth(const label depth)
{
    if (depth != depth_)
    {
        depth_ = depth;
        reset();
    }
}


// The lists of a non-coupled patch that the next outer iteration starts
// from: its face values, and the coefficients its evaluate() combines with
// the cells' values (a fixed gradient; a direction-mixed reference value
// and gradient).  Mixed together, they stay consistent: Anderson's weights
// sum to one, so a face value that was c_P + gradient/deltaCoeffs in every
// iterate is so in the mix.  valueFraction (which directions are fixed, as
// contact's active set) is the latest iterate's, not mixed.
namespace
{
    using namespace Foam;

    DynamicList<vectorField*> patchLists(fvPatchVectorField& pf)
    {
        DynamicList<vectorField*> lists;
        if (pf.coupled())
        {
            return lists;
        }
        lists.append(&pf);
        if (isA<fixedGradientFvPatchVectorField>(pf))
        {
            lists.append
            (
                &refCast<fixedGradientFvPatchVectorField>(pf).gradient()
            );
        }
        else if (isA<directionMixedFvPatchVectorField>(pf))
        {
            auto& dm = refCast<directionMixedFvPatchVectorField>(pf);
            lists.append(&dm.refValue());
            lists.append(&dm.refGrad());
        }
        outerIterationState* carried = dynamic_cast<outerIterationState*>(&pf);
        if (carried)
        {
            UPtrList<vectorField> more(carried->iterationState());
            forAll(more, i)
            {
                lists.append(&more[i]);
            }
        }
        return lists;
    }
}


// D's values first (cells, then every non-coupled patch's faces), then the
// patches' other lists
Foam::tmp<Foam::vectorField> Foam::andersonAcceleration::state
(
    const volVectorField& D
)
{
    auto& bf = const_cast<volVectorField&>(D).boundaryFieldRef();
    DynamicList<vector> x(D.primitiveField());
    for (const bool values : {true, false})
    {
        forAll(bf, patchi)
        {
            const DynamicList<vectorField*> lists(patchLists(bf[patchi]));
            forAll(lists, i)
            {
                if ((i == 0) == values)
                {
                    x.append(*lists[i]);
                }
            }
        }
    }
    return tmp<vectorField>(new vectorField(std::move(x)));
}


Foam::label Foam::andersonAcceleration::measured(const volVectorField& D)
{
    label n = D.size();
    for (const fvPatchVectorField& pf : D.boundaryField())
    {
        n += pf.coupled() ? 0 : pf.size();
    }
    return n;
}


bool Foam::andersonAcceleration::switched(const volVectorField& D)
{
    for (const fvPatchVectorField& pf : D.boundaryField())
    {
        const auto* carried = dynamic_cast<const outerIterationState*>(&pf);
        if (carried && carried->switched())
        {
            return true;
        }
    }
    return false;
}


void Foam::andersonAcceleration::setState
(
    volVectorField& D,
    const vectorField& x
)
{
    D.primitiveFieldRef() = SubList<vector>(x, D.size());
    auto& bf = D.boundaryFieldRef();
    label start = D.size();
    for (const bool values : {true, false})
    {
        forAll(bf, patchi)
        {
            const DynamicList<vectorField*> lists(patchLists(bf[patchi]));
            forAll(lists, i)
            {
                if ((i == 0) == values)
                {
                    // assigned as values (the face values too: no
                    // condition re-evaluated)
                    UList<vector>& list = *lists[i];
                    list.deepCopy(SubList<vector>(x, list.size(), start));
                    start += list.size();
                }
            }
        }
    }
    // the coupled patches from the cells: marked updated (the base
    // class's updateCoeffs only sets the flag), evaluated
    forAll(bf, patchi)
    {
        if (bf[patchi].coupled())
        {
            bf[patchi].fvPatchField<vector>::updateCoeffs();
            bf[patchi].initEvaluate(Pstream::commsTypes::blocking);
        }
    }
    forAll(bf, patchi)
    {
        if (bf[patchi].coupled())
        {
            bf[patchi].evaluate(Pstream::commsTypes::blocking);
        }
    }
}


void Foam::andersonAcceleration::mix
(
    const vectorField& x,
    vectorField& g,
    const label nMeasured,
    const vector& solved
)
{
    const vectorField f(g - x);
    push(f, g);
    if (dF_.size() < depth_)
    {
        return;
    }
    const scalarList gamma(leastSquares(f, nMeasured));
    forAll(gamma, j)
    {
        if (gamma[j] != 0)
        {
            g -= cmptMultiply(solved, gamma[j]*dG_[j]);
        }
    }
}


// ************************************************************************* //
