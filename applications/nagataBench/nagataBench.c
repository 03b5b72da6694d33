/*
 * nagataBench - speed and memory of the nagata core, flat against Nagata,
 * hierarchy against the paper's brute force, and against CGAL and Embree.
 *
 * Usage:
 *     nagataBench [-min N] [-max N] [-queries Q] [-rounds R] [-seconds S] [-csv FILE]
 *
 * Surfaces: icosahedral spheres of radius 1 from at least -min (default 1000)
 * to at most -max (default 1.5e6) triangles (80, 320, ... 1310720), the
 * default (jet) normals.  Query points (the same for every code): Q
 * (default 200000) uniform on the sphere, at a random distance up to one mean
 * edge length h from it (inside and out), in random order, each query cold;
 * and, as a contact patch queries, Q along a spiral, each query warm-started
 * from the previous one's answer ("warm").  Search radius 2h.  Each set of
 * queries is run R times (default 3), the codes interleaved, and the
 * fastest run counts.
 *
 * Per size it prints the build time of each model (flat, Nagata, arc) and of
 * the references, queries per second for flat, Nagata and arc through the
 * hierarchy and through brute force (as many as fit in S seconds, default
 * 1), the Newton iterations (mean, max), the patches projected on per query
 * and the bytes per triangle.  The references (references.h) answer the same
 * flat closest-point queries: CGAL's AABB_tree with its KD-tree of hints
 * (warm: the previous answer as the hint) and Embree's rtcPointQuery on one
 * thread (warm: the radius starts at the previous answer's triangle); their
 * queries per second and ours over theirs are printed.  The flat distances
 * of ours, CGAL and Embree on the cold queries must agree to 1e-12 h: the
 * largest differences are printed, and nagataBench exits with 1 (after
 * the row) when they do not, or when a query failed.
 *
 * Each row is also printed as a CSV line starting with "csv," (and written
 * to FILE with -csv); the last line names the columns.
 */
#define _POSIX_C_SOURCE 199309L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>

#include "nagata/nagata.h"
#include "nagata/shapes.h"
#include "references.h"

/* Largest difference allowed between the flat distances of ours, CGAL and
 * Embree on the same queries, in edge lengths h (the double rounding of
 * coordinates of order 1 is 1e-16). */
static const double agreement_tolerance = 1e-12;

/* Builds are repeated while they take less than this in total (small
 * surfaces), and the fastest counts: one build of a few milliseconds is at
 * the mercy of the other work on the machine. */
static const double build_seconds = 0.2;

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

/* Query points, 3*count coordinates, from the same seed for every size.
 * Uniform: on the sphere at a random distance up to h from it (inside and
 * out), in random order.  Coherent: along a spiral over the sphere,
 * sqrt(count) turns, so consecutive points are neighbours, as the faces of
 * a contact patch are. */
static double *make_points(long count, double h, int coherent)
{
    double *p = malloc(3*sizeof(double)*count);
    if (!p)
    {
        fprintf(stderr, "nagataBench: out of memory\n");
        exit(1);
    }
    unsigned long long rng = 42;
    double turns = sqrt((double)count);
    for (long k = 0; k < count; ++k)
    {
        double z, phi;
        if (coherent)
        {
            z = -1 + 2*(k + 0.5)/count;
            phi = 6.283185307179586*turns*(k + 0.5)/count;
        }
        else
        {
            z = ng_shape_random(&rng, -1, 1);
            phi = ng_shape_random(&rng, 0, 6.283185307179586);
        }
        double r = 1 + ng_shape_random(&rng, -h, h), s = sqrt(1 - z*z);
        p[3*k] = r*s*cos(phi);
        p[3*k + 1] = r*s*sin(phi);
        p[3*k + 2] = r*z;
    }
    return p;
}

/* Project the points in order until all are done or, for the brute force,
 * until max_seconds have passed.  warm: each query warm-started from the
 * previous answer's patch; otherwise cold.  distances (may be NULL): each
 * query's distance. */
static query_stats run_queries(const ng_surface *s, ng_search_method method,
                               const double *points, long count, double radius,
                               double max_seconds, int warm, double *distances)
{
    query_stats st;
    memset(&st, 0, sizeof st);
    ng_project_config cfg = ng_project_config_default();
    cfg.search = method;
    long iterations = 0, tested = 0;
    double t0 = now(), elapsed = 0;
    ng_index last = -1;
    while (st.queries < count)
    {
        ng_projection pr;
        ng_status status = ng_project_point(s, points + 3*st.queries, radius, last, &cfg,
                                            &pr);
        last = warm ? pr.patch : -1;
        st.failed += status != NG_OK;
        iterations += pr.iterations;
        tested += pr.patches_tested;
        if (pr.iterations > st.max_iterations)
        {
            st.max_iterations = pr.iterations;
        }
        if (distances)
        {
            distances[st.queries] = pr.distance;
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

/* Keep the faster of two runs of the same queries in *best. */
static void faster(query_stats *best, query_stats run)
{
    if (run.qps > best->qps)
    {
        *best = run;
    }
}

static bench_reference *build_reference(bench_engine engine, const ng_shape *m,
                                        double *seconds)
{
    double total = 0;
    bench_reference *r = NULL;
    *seconds = HUGE_VAL;
    do
    {
        char error[256] = "";
        bench_reference_destroy(r);
        double t0 = now();
        r = bench_reference_build(engine, m->points, m->n_points, m->triangles,
                                  m->n_triangles, error, sizeof error);
        double t = now() - t0;
        if (!r)
        {
            fprintf(stderr, "nagataBench: %s build failed: %s\n", bench_engine_name(engine),
                    error);
            exit(1);
        }
        *seconds = fmin(*seconds, t);
        total += t;
    } while (total < build_seconds);
    return r;
}

/* Queries per second of a reference engine on the points (all of them). */
static double run_reference(const bench_reference *r, const double *points, long count,
                            double radius, int warm, double *distances, long *failed)
{
    double t0 = now();
    *failed += bench_reference_distances(r, points, count, radius, warm, distances);
    return count/(now() - t0);
}

static double max_difference(const double *a, const double *b, long count)
{
    double worst = 0;
    for (long i = 0; i < count; ++i)
    {
        worst = fmax(worst, fabs(a[i] - b[i]));
    }
    return worst;
}

static ng_surface *build_once(const ng_shape *m, ng_surface_model model, double *seconds)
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

static ng_surface *build(const ng_shape *m, ng_surface_model model, double *seconds)
{
    double total = 0, t;
    ng_surface *s = NULL;
    *seconds = HUGE_VAL;
    do
    {
        ng_surface_destroy(s);
        s = build_once(m, model, &t);
        *seconds = fmin(*seconds, t);
        total += t;
    } while (total < build_seconds);
    return s;
}

/* Embree's hierarchy over our patches (bench_reference_build_patches): its
 * build time, cold and warm queries per second (the fastest of rounds),
 * the largest difference of its cold distances from ours (d_ours, in h)
 * and its failed queries. */
typedef struct patch_reference_stats
{
    double build_s, qps, qps_warm, max_diff;
    long failed;
} patch_reference_stats;

static patch_reference_stats run_patch_reference(const ng_surface *s, const double *cold,
                                                 const double *coherent, long count,
                                                 double radius, int rounds,
                                                 const double *d_ours, double h)
{
    patch_reference_stats st = {HUGE_VAL, 0, 0, 0, 0};
    double *d = malloc(sizeof(double)*count), total = 0;
    bench_reference *r = NULL;
    char error[256] = "";
    do
    {
        bench_reference_destroy(r);
        double t0 = now();
        r = bench_reference_build_patches(s, error, sizeof error);
        double t = now() - t0;
        if (!r || !d)
        {
            fprintf(stderr, "nagataBench: %s\n", r ? "out of memory" : error);
            exit(1);
        }
        st.build_s = fmin(st.build_s, t);
        total += t;
    } while (total < build_seconds);
    for (int round = 0; round < rounds; ++round)
    {
        st.qps = fmax(st.qps, run_reference(r, cold, count, radius, 0, d, &st.failed));
        st.max_diff = max_difference(d, d_ours, count)/h;
        st.qps_warm = fmax(st.qps_warm, run_reference(r, coherent, count, radius, 1, d,
                                                      &st.failed));
    }
    bench_reference_destroy(r);
    free(d);
    return st;
}

static void usage(void)
{
    fprintf(stderr, "usage: nagataBench [-min N] [-max N] [-queries Q] [-rounds R]"
                    " [-seconds S] [-csv FILE]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    double min_tris = 1000, max_tris = 1.5e6, seconds = 1;
    long queries = 200000;
    int rounds = 3;
    const char *csv_path = NULL;
    for (int i = 1; i < argc; ++i)
    {
        if (i + 1 >= argc) usage();
        if (!strcmp(argv[i], "-min")) min_tris = atof(argv[++i]);
        else if (!strcmp(argv[i], "-max")) max_tris = atof(argv[++i]);
        else if (!strcmp(argv[i], "-queries")) queries = atol(argv[++i]);
        else if (!strcmp(argv[i], "-seconds")) seconds = atof(argv[++i]);
        else if (!strcmp(argv[i], "-rounds")) rounds = atoi(argv[++i]);
        else if (!strcmp(argv[i], "-csv")) csv_path = argv[++i];
        else usage();
    }
    if (queries < 1 || seconds <= 0 || rounds < 1 || max_tris < min_tris) usage();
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
                         "newton_mean,newton_max,patches_per_query,failed,"
                         "bytes_per_triangle_flat,qps_flat_bvh_coherent,"
                         "build_cgal_s,qps_cgal,qps_cgal_coherent,"
                         "build_embree_s,qps_embree,qps_embree_coherent,"
                         "max_diff_cgal,max_diff_embree,max_diff_cgal_embree,edge_length,"
                         "build_embree_patches_s,qps_embree_patches,"
                         "qps_embree_patches_coherent,max_diff_embree_patches";
    if (csv) fprintf(csv, "%s\n", header);

    printf("nagataBench: spheres, queries within one edge length h, search radius 2h;\n"
           "CGAL AABB_tree (accelerated) and Embree rtcPointQuery (1 thread) on the flat\n"
           "triangles and the same points, and Embree over our Nagata patches (its\n"
           "callback our test, bounds and Newton); queries/s, cold unless \"warm\"\n");
    /* one untimed build of each kind first, so that no row's build time
     * includes a library's start-up (Embree's device, first page faults) */
    {
        ng_shape m = ng_shape_sphere(1, 1.0);
        double ignored;
        ng_surface_destroy(build(&m, NG_MODEL_NAGATA, &ignored));
        bench_reference_destroy(build_reference(BENCH_CGAL, &m, &ignored));
        bench_reference_destroy(build_reference(BENCH_EMBREE, &m, &ignored));
        ng_shape_free(&m);
    }
    int disagree = 0;
    for (int level = 1; level <= 8; ++level)
    {
        double n = 20*pow(4, level);
        if (n < min_tris) continue;
        if (n > max_tris) break;
        ng_shape m = ng_shape_sphere(level, 1.0);
        double t_flat, t_nagata, t_arc, t_cgal, t_embree;
        ng_surface *flat = build(&m, NG_MODEL_FLAT, &t_flat);
        ng_surface *nagata = build(&m, NG_MODEL_NAGATA, &t_nagata);
        ng_surface *arc = build(&m, NG_MODEL_ARC, &t_arc);
        bench_reference *cgal = build_reference(BENCH_CGAL, &m, &t_cgal);
        bench_reference *embree = build_reference(BENCH_EMBREE, &m, &t_embree);
        double bytes = (double)ng_surface_bytes(nagata)/m.n_triangles;
        double bytes_flat = (double)ng_surface_bytes(flat)/m.n_triangles;
        double h = ng_surface_length_scale(nagata), radius = 2*h;

        double *cold = make_points(queries, h, 0), *coherent = make_points(queries, h, 1);
        double *d_flat = malloc(sizeof(double)*queries), *d_cgal = malloc(sizeof(double)*queries),
               *d_embree = malloc(sizeof(double)*queries),
               *d_nagata = malloc(sizeof(double)*queries),
               *d_scratch = malloc(sizeof(double)*queries);
        if (!d_flat || !d_cgal || !d_embree || !d_nagata || !d_scratch)
        {
            fprintf(stderr, "nagataBench: out of memory\n");
            return 1;
        }
        /* the timed runs in rounds, the codes interleaved, the fastest round
         * of each kept: other work on the machine slows some rounds */
        query_stats fb = {0}, nb = {0}, fw = {0}, nw = {0}, ab = {0};
        double q_cgal = 0, q_embree = 0, qw_cgal = 0, qw_embree = 0;
        long ref_failed = 0;
        for (int round = 0; round < rounds; ++round)
        {
            faster(&fb, run_queries(flat, NG_SEARCH_BVH, cold, queries, radius, 1e30, 0,
                                    d_flat));
            faster(&nb, run_queries(nagata, NG_SEARCH_BVH, cold, queries, radius, 1e30, 0,
                                    d_nagata));
            faster(&fw, run_queries(flat, NG_SEARCH_BVH, coherent, queries, radius, 1e30, 1,
                                    NULL));
            faster(&nw, run_queries(nagata, NG_SEARCH_BVH, coherent, queries, radius, 1e30, 1,
                                    NULL));
            faster(&ab, run_queries(arc, NG_SEARCH_BVH, cold, queries, radius, 1e30, 0, NULL));
            q_cgal = fmax(q_cgal, run_reference(cgal, cold, queries, radius, 0, d_cgal,
                                                &ref_failed));
            q_embree = fmax(q_embree, run_reference(embree, cold, queries, radius, 0, d_embree,
                                                    &ref_failed));
            /* the coherent points' distances are not compared */
            qw_cgal = fmax(qw_cgal, run_reference(cgal, coherent, queries, radius, 1,
                                                  d_scratch, &ref_failed));
            qw_embree = fmax(qw_embree, run_reference(embree, coherent, queries, radius, 1,
                                                      d_scratch, &ref_failed));
        }
        query_stats fr = run_queries(flat, NG_SEARCH_BRUTE_FORCE, cold, queries, radius,
                                     seconds, 0, NULL);
        query_stats nr = run_queries(nagata, NG_SEARCH_BRUTE_FORCE, cold, queries, radius,
                                     seconds, 0, NULL);
        patch_reference_stats ep = run_patch_reference(nagata, cold, coherent, queries,
                                                       radius, rounds, d_nagata, h);
        double diff_cgal = max_difference(d_flat, d_cgal, queries)/h;
        double diff_embree = max_difference(d_flat, d_embree, queries)/h;
        double diff_ref = max_difference(d_cgal, d_embree, queries)/h;
        long failed = fb.failed + nb.failed + fw.failed + nw.failed + ab.failed + fr.failed
                    + nr.failed + ref_failed + ep.failed;

        printf("\n%zu triangles, h = %.4g\n", m.n_triangles, h);
        printf("  build [us/triangle]  flat %.2f  Nagata %.2f  arc %.2f  CGAL %.2f  Embree %.2f;"
               "  bytes/triangle flat %.0f  Nagata %.0f\n",
               1e6*t_flat/m.n_triangles, 1e6*t_nagata/m.n_triangles, 1e6*t_arc/m.n_triangles,
               1e6*t_cgal/m.n_triangles, 1e6*t_embree/m.n_triangles, bytes_flat, bytes);
        printf("  cold    flat %.0f  Nagata %.0f  arc %.0f  CGAL %.0f  Embree %.0f\n",
               fb.qps, nb.qps, ab.qps, q_cgal, q_embree);
        printf("          flat/CGAL %.2fx  Nagata/CGAL %.2fx  flat/Embree %.2fx"
               "  Nagata/Embree %.2fx\n", fb.qps/q_cgal, nb.qps/q_cgal, fb.qps/q_embree,
               nb.qps/q_embree);
        printf("  warm    flat %.0f  Nagata %.0f  CGAL (hint) %.0f  Embree (radius) %.0f\n",
               fw.qps, nw.qps, qw_cgal, qw_embree);
        printf("          flat/CGAL %.2fx  Nagata/CGAL %.2fx  flat/Embree %.2fx"
               "  Nagata/Embree %.2fx\n", fw.qps/qw_cgal, nw.qps/qw_cgal, fw.qps/qw_embree,
               nw.qps/qw_embree);
        printf("  Embree over our patches: build %.2f us/triangle;  cold %.0f (Nagata/it %.2fx)"
               "  warm %.0f (Nagata/it %.2fx);  max |distance difference|/h %.2e\n",
               1e6*ep.build_s/m.n_triangles, ep.qps, nb.qps/ep.qps, ep.qps_warm,
               nw.qps/ep.qps_warm, ep.max_diff);
        printf("  brute   flat %.1f  Nagata %.1f;  Newton mean %.2f max %d, arc %.2f;"
               "  patches/query %.2f;  failed %ld\n", fr.qps, nr.qps, nb.mean_iterations,
               nb.max_iterations, ab.mean_iterations, nb.mean_tested, failed);
        printf("  agree   max |distance difference|/h: flat-CGAL %.2e  flat-Embree %.2e"
               "  CGAL-Embree %.2e\n", diff_cgal, diff_embree, diff_ref);
        char row[1024];
        snprintf(row, sizeof row,
                 "%zu,%.6f,%.6f,%.1f,%.1f,%.1f,%.1f,%.6f,%.1f,%.3f,%.2f,%.2f,%.3f,%d,%.3f,%ld,"
                 "%.1f,%.1f,%.6f,%.1f,%.1f,%.6f,%.1f,%.1f,%.3e,%.3e,%.3e,%.6e,"
                 "%.6f,%.1f,%.1f,%.3e",
                 m.n_triangles, t_flat, t_nagata, bytes, fb.qps, nb.qps, nw.qps, t_arc, ab.qps,
                 ab.mean_iterations, fr.qps, nr.qps, nb.mean_iterations, nb.max_iterations,
                 nb.mean_tested, failed, bytes_flat, fw.qps, t_cgal, q_cgal, qw_cgal,
                 t_embree, q_embree, qw_embree, diff_cgal, diff_embree, diff_ref, h,
                 ep.build_s, ep.qps, ep.qps_warm, ep.max_diff);
        printf("csv,%s\n", row);
        if (csv) fprintf(csv, "%s\n", row);
        fflush(stdout);
        if (!(fmax(diff_cgal, fmax(diff_embree, diff_ref)) <= agreement_tolerance)
            || !(ep.max_diff <= agreement_tolerance) || failed)
        {
            fprintf(stderr, "nagataBench: FAILED at %zu triangles: the flat distances of"
                    " ours, CGAL and Embree differ by up to %.2e h, the Nagata distances of"
                    " ours and Embree over our patches by %.2e h (allowed %.0e h), %ld"
                    " queries failed\n", m.n_triangles,
                    fmax(diff_cgal, fmax(diff_embree, diff_ref)), ep.max_diff,
                    agreement_tolerance, failed);
            disagree = 1;
        }
        free(cold);
        free(coherent);
        free(d_flat);
        free(d_cgal);
        free(d_embree);
        free(d_nagata);
        free(d_scratch);
        bench_reference_destroy(cgal);
        bench_reference_destroy(embree);
        ng_surface_destroy(flat);
        ng_surface_destroy(nagata);
        ng_surface_destroy(arc);
        ng_shape_free(&m);
    }
    printf("csv columns: %s\n", header);
    if (csv) fclose(csv);
    return disagree;
}
