/*
 * contact.c - penalty normal contact and Coulomb friction (return mapping).
 */
#include <string.h>

#include "internal.h"
#include "nagata/contact.h"

static int finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/*
 * Friction as elastoplasticity of the interface (Wriggers, Computational
 * Contact Mechanics, sec. 5.2): the stick part is an elastic spring k_t on
 * the slip increment, the slip part the Coulomb limit mu p; the return
 * mapping is the radial projection onto the cone.  The history traction
 * lives in the old tangent plane: its tangential part in the new plane is
 * rescaled to the old magnitude (a rotation for small changes of m).
 */
ng_status ng_contact_evaluate(const ng_contact_law *law, double gap,
                              const double m[3], const double position[3],
                              const ng_contact_history *history,
                              ng_contact_result *out)
{
    memset(out, 0, sizeof *out);
    if (!law || !(law->penalty > 0) || !(law->friction >= 0)
     || !isfinite(law->penalty) || !isfinite(law->friction)
     || (law->friction > 0 && !(law->tangential_penalty > 0))
     || !isfinite(gap) || !m || !finite3(m) || !position || !finite3(position)
     || (history && (!finite3(history->traction_t) || !finite3(history->position))))
    {
        return NG_ERR_INVALID;
    }
    if (!(gap < 0))
    {
        return NG_OK;
    }
    out->active = 1;
    out->pressure = -law->penalty*gap;
    for (int i = 0; i < 3; ++i)
    {
        out->traction[i] = out->pressure*m[i];
    }
    if (law->friction == 0)
    {
        return NG_OK;
    }

    double trial[3] = {0, 0, 0};
    if (history)
    {
        double old[3], slip[3];
        memcpy(old, history->traction_t, sizeof old);
        double old_mag = ng_norm(old);
        ng_axpy(old, -ng_dot(old, m), m, old);
        double new_mag = ng_norm(old);
        if (new_mag > 0)
        {
            ng_scale(old, old_mag/new_mag);
        }
        ng_sub(position, history->position, slip);
        ng_axpy(slip, -ng_dot(slip, m), m, slip);
        ng_axpy(old, -law->tangential_penalty, slip, trial);
        memcpy(out->slip, slip, sizeof slip);
        memcpy(out->history_t, old, sizeof old);
    }
    /* The cone's edge, moved by NG_SLIP_BAND to keep the last state: a
     * slipping point stays on the cone, a sticking one keeps its trial */
    const int was_slipping = history && history->slipping;
    double limit = law->friction*out->pressure, mag = ng_norm(trial);
    double edge = limit*(was_slipping ? 1 - NG_SLIP_BAND : 1 + NG_SLIP_BAND);
    out->across_stiffness = 1;
    if (mag > 0 && mag >= edge)
    {
        ng_scale(trial, limit/mag);
        out->across_stiffness = limit/mag;
        out->slipping = 1;
    }
    else
    {
        for (int i = 0; i < 3; ++i)
        {
            out->stick_offset[i] =
                out->history_t[i]/law->tangential_penalty - out->slip[i];
        }
    }
    memcpy(out->traction_t, trial, sizeof trial);
    ng_axpy(out->traction, 1, trial, out->traction);
    return NG_OK;
}

ng_status ng_contact_relax_explicit(const ng_contact_law *law, double gap,
                                    const double m[3], double K, double omega,
                                    const double t_old[3], const double t_law[3],
                                    int sticking, double t_new[3])
{
    memset(t_new, 0, 3*sizeof *t_new);
    if (!law || !(law->penalty > 0) || !(law->friction >= 0) || !isfinite(law->penalty)
     || (law->friction > 0 && !(law->tangential_penalty > 0))
     || !isfinite(gap) || !m || !finite3(m) || !(K > 0) || !isfinite(K)
     || !(omega > 0) || !(omega <= 1) || !t_old || !finite3(t_old) || !t_law || !finite3(t_law))
    {
        return NG_ERR_INVALID;
    }
    const double k = law->penalty;
    const double p_old = fmax(ng_dot(t_old, m), 0);
    double tt_old[3], tt[3];
    ng_axpy(t_old, -ng_dot(t_old, m), m, tt_old);
    const double p = fmax(p_old + omega*K/(K + k)*(-k*gap - p_old), 0);
    const double ft = sticking ? K/(K + law->tangential_penalty) : 1;
    for (int i = 0; i < 3; ++i)
    {
        tt[i] = tt_old[i] + omega*ft*(t_law[i] - tt_old[i]);
    }
    const double limit = law->friction*p, mag = ng_norm(tt);
    if (mag > limit)
    {
        ng_scale(tt, limit/mag);
    }
    for (int i = 0; i < 3; ++i)
    {
        t_new[i] = p*m[i] + tt[i];
    }
    return NG_OK;
}

static double fan_area(const double x0[3], const double x1[3],
                       const double centre[3])
{
    double e0[3], e1[3], c[3];
    ng_sub(x0, centre, e0);
    ng_sub(x1, centre, e1);
    ng_cross(e0, e1, c);
    return 0.5*ng_norm(c);
}

/*
 * Two rules for the mean, with errors of opposite sign on a quadratic gap:
 * the centre's value (the midpoint rule), and the mean of the gap linear on
 * each fan triangle (centre, corner k, corner k + 1), each triangle's the
 * mean of its three values, weighted by its area.  On a square of side h
 * and g = x.H x/2 the first errs by -h^2 tr(H)/24, the second by
 * +h^2 tr(H)/24, so their mean is exact on parallelograms:
 *   mean = (2/3) g_c + (1/3) sum w_k g_k,  w_k = (A_(k-1) + A_k)/2A.
 * Both give g(c) for a linear gap (the area centroid c satisfies
 * c = c/3 + (2/3) sum w_k x_k).
 */
ng_status ng_contact_face_gap(int n, const double (*corners)[3],
                              const double centre[3], double gap_centre,
                              const double *gap_samples, double *mean_gap)
{
    *mean_gap = 0;
    if (n < 3 || !corners || !centre || !gap_samples || !finite3(centre)
     || !isfinite(gap_centre))
    {
        return NG_ERR_INVALID;
    }
    double area = 0, sum = 0;
    for (int k = 0; k < n; ++k)
    {
        const int next = (k + 1) % n;
        if (!finite3(corners[k]) || !isfinite(gap_samples[k]))
        {
            return NG_ERR_INVALID;
        }
        const double a = fan_area(corners[k], corners[next], centre);
        area += a;
        sum += a*(gap_samples[k] + gap_samples[next])/2;
    }
    if (!(area > 0))
    {
        return NG_ERR_INVALID;
    }
    *mean_gap = (2*gap_centre + sum/area)/3;
    return NG_OK;
}
