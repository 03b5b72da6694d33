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

