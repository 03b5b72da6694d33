/*
 * helpers.c - shared by the core's test groups.
 */
#include "tests.h"

ng_surface *test_build(const ng_shape *m, ng_surface_model model,
                       ng_normal_weighting normals)
{
    ng_surface_config cfg = ng_surface_config_default();
    cfg.model = model;
    cfg.normals = normals;
    ng_surface_input in = ng_shape_input(m);
    ng_surface *s = NULL;
    ng_surface_info info;
    ng_status st = ng_surface_build(&in, &cfg, &s, &info);
    if (st != NG_OK)
    {
        fail_msg("surface build failed: %s (item %ld)", ng_strerror(st), info.bad_item);
    }
    return s;
}


double test_sphere_gap(const double x[3], double r)
{
    return sqrt(x[0]*x[0] + x[1]*x[1] + x[2]*x[2]) - r;
}

double test_cylinder_gap(const double x[3], double r)
{
    return sqrt(x[0]*x[0] + x[1]*x[1]) - r;
}

double test_max_error(const ng_surface *s, double (*gap)(const double[3], double),
                      double r, int n)
{
    double worst = 0;
    for (size_t t = 0; t < ng_surface_n_triangles(s); ++t)
    {
        for (int i = 0; i <= n; ++i)
        {
            for (int j = 0; j <= i; ++j)
            {
                double x[3];
                ng_patch_point(s, (ng_index)t, (double)i/n, (double)j/n, x);
                worst = fmax(worst, fabs(gap(x, r)));
            }
        }
    }
    return worst;
}
