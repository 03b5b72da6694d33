// Anderson's next iterate in place of the solve's D (andersonAcceleration):
// the cells' values, the non-coupled patches' face values and coefficients
// and what conditions carry between iterations mixed as one state, so that
// no condition's update is re-run for values it computes again at the next
// matrix.  A switch of a discrete state (contact's active set, stick or
// slip) changes the map: the history of the old one is dropped.
{
    if (andersonAcceleration::switched(D))
    {
        acceleration.restart();
    }
    vectorField x(andersonAcceleration::state(D));
    acceleration.mix
    (
        Dstart, x, andersonAcceleration::measured(D),
        cmptMag(vector(mesh.solutionD()) + vector::one)/2
    );
    andersonAcceleration::setState(D, x);
}
