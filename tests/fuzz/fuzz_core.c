/*
 * fuzz_core.c - libFuzzer target for the nagata core: a surface built from
 * arbitrary doubles (NaN and infinities included) and connectivity (out of
 * range, repeated, inconsistent), with arbitrary settings, then projections
 * of arbitrary points.  The core must return a status, never crash, and
 * never hand out a non-finite projection.
 *
 * Built and run for 60 s by tests/Alltest (check_fuzz in tests/cases/checks.sh):
 * clang -fsanitize=fuzzer,address,undefined, the core's sources, -lm; run longer
 * by hand with -max_total_time=N and a corpus folder.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nagata/nagata.h"

typedef struct reader
{
    const uint8_t *data;
    size_t size, pos;
} reader;

static uint8_t next_byte(reader *r)
{
    return r->pos < r->size ? r->data[r->pos++] : 0;
}

/* A double: either raw bits (any value) or a small, well-behaved number. */
static double next_double(reader *r)
{
    uint8_t kind = next_byte(r);
    if (kind < 32)
    {
        uint64_t bits = 0;
        for (int i = 0; i < 8; ++i)
        {
            bits = bits << 8 | next_byte(r);
        }
        double x;
        memcpy(&x, &bits, sizeof x);
        return x;
    }
    return ((int)next_byte(r) - 128)/16.0 + (kind & 7)/64.0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    reader r = {data, size, 0};
    size_t np = 1 + next_byte(&r)%24, nt = 1 + next_byte(&r)%32;
    double *points = malloc(3*np*sizeof *points);
    double *normals = malloc(3*np*sizeof *normals);
    ng_index *tris = malloc(3*nt*sizeof *tris);
    for (size_t i = 0; i < 3*np; ++i)
    {
        points[i] = next_double(&r);
        normals[i] = next_double(&r);
    }
    for (size_t i = 0; i < 3*nt; ++i)
    {
        tris[i] = (ng_index)(next_byte(&r)%(np + 2)) - (next_byte(&r) == 255);
    }
    ng_surface_config cfg = ng_surface_config_default();
    uint8_t opt = next_byte(&r);
    cfg.model = (ng_surface_model)(opt & 1);
    cfg.normals = (ng_normal_weighting)((opt >> 1)%6);
    cfg.boundary = (ng_boundary_normals)((opt >> 4) & 1);
    cfg.crease_edges = (ng_crease_edges)((opt >> 5) & 1);
    cfg.flip_normals = (opt >> 6) & 1;
    cfg.orient_consistently = (opt >> 7) & 1;
    cfg.feature_angle = next_byte(&r)*180.0/255.0;

    ng_surface_input in = {np, points, nt, tris, normals};
    ng_surface *s = NULL;
    ng_surface_info info;
    ng_status st = ng_surface_build(&in, &cfg, &s, &info);
    if ((st == NG_OK) != (s != NULL) || st != info.status)
    {
        abort();
    }
    if (s)
    {
        for (int q = 0; q < 8 && r.pos < r.size; ++q)
        {
            double p[3] = {next_double(&r), next_double(&r), next_double(&r)};
            double radius = fabs(next_double(&r));
            ng_project_config pc = ng_project_config_default();
            pc.search = (ng_search_method)(next_byte(&r) & 1);
            ng_projection pr;
            ng_status ps = ng_project_point(s, p, radius, (ng_index)next_byte(&r) - 8,
                                            &pc, &pr);
            if (ps == NG_OK || ps == NG_ERR_MAXITER)
            {
                if (!isfinite(pr.gap) || !isfinite(pr.point[0]) || !isfinite(pr.point[1])
                 || !isfinite(pr.point[2]) || !isfinite(pr.normal[0])
                 || !isfinite(pr.normal[1]) || !isfinite(pr.normal[2])
                 || !isfinite(pr.eta) || !isfinite(pr.zeta) || pr.patch < 0)
                {
                    abort();
                }
            }
            else if (ps != NG_NOT_FOUND && ps != NG_ERR_INVALID)
            {
                abort();
            }
        }
        ng_surface_destroy(s);
    }
    free(points);
    free(normals);
    free(tris);
    return 0;
}
