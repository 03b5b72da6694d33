/*
 * nagataBench - speed and memory of the nagata core, flat against Nagata,
 * hierarchy against the paper's brute force.
 *
 * Usage:
 *     nagataBench [-min N] [-max N] [-queries Q] [-seconds S] [-csv FILE]
 *
 * Surfaces: icosahedral spheres of radius 1 from at least -min (default 1000)
 * to at most -max (default 1.5e6) triangles (1280, 5120, ... 1310720), the
 * default (jet) normals.  Query points: uniform on the sphere, at a random distance up to
 * one mean edge length h from it (inside and out), search radius 2h, cold
 * (no warm start); and, as a contact patch queries, along a spiral with each
 * query warm-started from the previous one's patch ("warm").  Per size it
 * prints the build time of each model (flat, Nagata, arc), queries per
 * second for flat, Nagata and arc through the hierarchy (Q queries, default 200000) and through brute
 * force (as many as fit in S seconds, default 1),
 * the Newton iterations (mean, max), the patches projected on per query and
 * the bytes per triangle.  Each row is also printed as a CSV line starting
 * with "csv," (and written to FILE with -csv).
 */
#define _POSIX_C_SOURCE 199309L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>

#include "nagata/nagata.h"
#include "nagata/shapes.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}

typedef struct query_stats
{
    double qps;
    double mean_iterations;
    int max_iterations;
    double mean_tested;
    long queries;
    long failed;
} query_stats;

static void sample(unsigned long long *rng, double h, double p[3])
{
    double z = ng_shape_random(rng, -1, 1), phi = ng_shape_random(rng, 0, 6.283185307179586);
    double r = 1 + ng_shape_random(rng, -h, h), s = sqrt(1 - z*z);
    p[0] = r*s*cos(phi);
    p[1] = r*s*sin(phi);
    p[2] = r*z;
}

/* Points along a spiral over the sphere, sqrt(count) turns: consecutive
 * points are neighbours, as the faces of a contact patch are. */
static void spiral(long k, long count, unsigned long long *rng, double h, double p[3])
{
    double turns = sqrt((double)count);
    double z = -1 + 2*(k + 0.5)/count, phi = 6.283185307179586*turns*(k + 0.5)/count;
    double r = 1 + ng_shape_random(rng, -h, h), s = sqrt(1 - z*z);
    p[0] = r*s*cos(phi);
    p[1] = r*s*sin(phi);
    p[2] = r*z;
}

/* Run queries until max_queries are done or, for the brute force, until
 * max_seconds have passed.  coherent: spiral order, each query warm-started
 * from the previous answer's patch; otherwise uniform random, cold. */
static query_stats run_queries(const ng_surface *s, ng_search_method method,
                               long max_queries, double max_seconds, int coherent)
{
    query_stats st;
    memset(&st, 0, sizeof st);
    ng_project_config cfg = ng_project_config_default();
    cfg.search = method;
    double h = ng_surface_length_scale(s);
    unsigned long long rng = 42;
    long iterations = 0, tested = 0;
    double t0 = now(), elapsed = 0;
    ng_index warm = -1;
    while (st.queries < max_queries)
    {
        double p[3];
        if (coherent)
        {
            spiral(st.queries, max_queries, &rng, h, p);
        }
        else
        {
            sample(&rng, h, p);
        }
        ng_projection pr;
        ng_status status = ng_project_point(s, p, 2*h, warm, &cfg, &pr);
        warm = coherent ? pr.patch : -1;
        st.failed += status != NG_OK;
        iterations += pr.iterations;
        tested += pr.patches_tested;
        if (pr.iterations > st.max_iterations)
        {
            st.max_iterations = pr.iterations;
        }
        ++st.queries;
        if ((st.queries & 15) == 0 && (elapsed = now() - t0) > max_seconds)
        {
            break;
        }
    }
    elapsed = now() - t0;
    st.qps = st.queries/elapsed;
    st.mean_iterations = (double)iterations/st.queries;
    st.mean_tested = (double)tested/st.queries;
    return st;
}

static ng_surface *build(const ng_shape *m, ng_surface_model model, double *seconds)
{
    ng_surface_config cfg = ng_surface_config_default();
    cfg.model = model;
    ng_surface_input in = ng_shape_input(m);
    ng_surface *s = NULL;
    ng_surface_info info;
    double t0 = now();
    ng_status st = ng_surface_build(&in, &cfg, &s, &info);
    *seconds = now() - t0;
    if (st != NG_OK)
    {
        fprintf(stderr, "nagataBench: surface build failed: %s (item %ld)\n",
                ng_strerror(st), info.bad_item);
        exit(1);
    }
    return s;
}

static void usage(void)
{
    fprintf(stderr, "usage: nagataBench [-min N] [-max N] [-queries Q] [-seconds S]"
                    " [-csv FILE]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    double min_tris = 1000, max_tris = 1.5e6, seconds = 1;
    long queries = 200000;
    const char *csv_path = NULL;
    for (int i = 1; i < argc; ++i)
    {
        if (i + 1 >= argc) usage();
        if (!strcmp(argv[i], "-min")) min_tris = atof(argv[++i]);
        else if (!strcmp(argv[i], "-max")) max_tris = atof(argv[++i]);
        else if (!strcmp(argv[i], "-queries")) queries = atol(argv[++i]);
        else if (!strcmp(argv[i], "-seconds")) seconds = atof(argv[++i]);
        else if (!strcmp(argv[i], "-csv")) csv_path = argv[++i];
        else usage();
    }
    if (queries < 1 || seconds <= 0 || max_tris < min_tris) usage();
    FILE *csv = csv_path ? fopen(csv_path, "w") : NULL;
    if (csv_path && !csv)
    {
        fprintf(stderr, "nagataBench: cannot write %s\n", csv_path);
        return 1;
    }
    const char *header = "triangles,build_flat_s,build_nagata_s,bytes_per_triangle,"
                         "qps_flat_bvh,qps_nagata_bvh,qps_nagata_bvh_coherent,"
                         "build_arc_s,qps_arc_bvh,arc_newton_mean,"
                         "qps_flat_brute,qps_nagata_brute,"
                         "newton_mean,newton_max,patches_per_query,failed";
    if (csv) fprintf(csv, "%s\n", header);

    printf("nagataBench: spheres, queries within one edge length h, search radius 2h\n");
    printf("%9s %8s %8s %6s %10s %10s %10s %8s %10s %9s %9s %6s %4s %6s\n", "triangles",
           "build-fl", "build-ng", "B/tri", "flat BVH/s", "ngt BVH/s", "ngt warm/s",
           "build-arc", "arc BVH/s", "flat bf/s", "ngt bf/s", "Newton", "max", "tested");
    for (int level = 1; level <= 8; ++level)
    {
        double n = 20*pow(4, level);
        if (n < min_tris) continue;
        if (n > max_tris) break;
        ng_shape m = ng_shape_sphere(level, 1.0);
        double t_flat, t_nagata, t_arc;
        ng_surface *flat = build(&m, NG_MODEL_FLAT, &t_flat);
        ng_surface *nagata = build(&m, NG_MODEL_NAGATA, &t_nagata);
        ng_surface *arc = build(&m, NG_MODEL_ARC, &t_arc);
        double bytes = (double)ng_surface_bytes(nagata)/m.n_triangles;
        query_stats fb = run_queries(flat, NG_SEARCH_BVH, queries, 1e30, 0);
        query_stats nb = run_queries(nagata, NG_SEARCH_BVH, queries, 1e30, 0);
        query_stats nw = run_queries(nagata, NG_SEARCH_BVH, queries, 1e30, 1);
        query_stats ab = run_queries(arc, NG_SEARCH_BVH, queries, 1e30, 0);
        query_stats fr = run_queries(flat, NG_SEARCH_BRUTE_FORCE, queries, seconds, 0);
        query_stats nr = run_queries(nagata, NG_SEARCH_BRUTE_FORCE, queries, seconds, 0);
        printf("%9zu %7.3fs %7.3fs %6.0f %10.0f %10.0f %10.0f %7.3fs %10.0f %9.1f %9.1f %6.2f %4d %6.2f\n",
               m.n_triangles, t_flat, t_nagata, bytes, fb.qps, nb.qps, nw.qps, t_arc, ab.qps,
               fr.qps, nr.qps, nb.mean_iterations, nb.max_iterations, nb.mean_tested);
        char row[512];
        snprintf(row, sizeof row,
                 "%zu,%.6f,%.6f,%.1f,%.1f,%.1f,%.1f,%.6f,%.1f,%.3f,%.2f,%.2f,%.3f,%d,%.3f,%ld",
                 m.n_triangles, t_flat, t_nagata, bytes, fb.qps, nb.qps, nw.qps, t_arc, ab.qps,
                 ab.mean_iterations, fr.qps, nr.qps, nb.mean_iterations, nb.max_iterations,
                 nb.mean_tested, fb.failed + nb.failed + nw.failed + ab.failed + fr.failed
                 + nr.failed);
        printf("csv,%s\n", row);
        if (csv) fprintf(csv, "%s\n", row);
        fflush(stdout);
        ng_surface_destroy(flat);
        ng_surface_destroy(nagata);
        ng_surface_destroy(arc);
        ng_shape_free(&m);
    }
    printf("csv columns: %s\n", header);
    if (csv) fclose(csv);
    return 0;
}
