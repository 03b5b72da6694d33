/*
 * references.h - the benchmark's reference closest-point codes, behind a C
 * interface (references.C, C++): CGAL 5.5's AABB_tree with
 * accelerate_distance_queries() and Embree 3.13's rtcPointQuery on one
 * thread with a closest-point-on-triangle callback that shrinks the query
 * radius (the pattern of Embree's closest_point tutorial).  Benchmark only:
 * the core depends on neither.
 */
#ifndef NAGATA_BENCH_REFERENCES_H
#define NAGATA_BENCH_REFERENCES_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum bench_engine
{
    BENCH_CGAL = 0,
    BENCH_EMBREE
} bench_engine;

typedef struct bench_reference bench_reference;

/* The engine's search structure over the flat triangles (3*n_triangles
 * indices into 3*n_points coordinates; both copied, the caller keeps
 * ownership), built completely: CGAL's tree and its KD-tree of hints,
 * Embree's committed scene.  NULL on failure, with a message in
 * error[error_size]. */
bench_reference *bench_reference_build(bench_engine engine, const double *points,
                                       size_t n_points, const int32_t *triangles,
                                       size_t n_triangles, char *error,
                                       size_t error_size);

/* Embree's hierarchy over the patches of surface (kept by the caller): a
 * user geometry bounded by the patches' control-net boxes, whose point-query
 * callback projects on each patch it reaches with ng_project_candidate, as
 * our own search would, and whose winner's answer ng_projection_at fills;
 * distances are then to the surface (Nagata, or the surface's model).  NULL
 * on failure, with a message. */
struct ng_surface;
bench_reference *bench_reference_build_patches(const struct ng_surface *surface,
                                               char *error, size_t error_size);

/* distances[i]: the distance of queries[3i..3i+2] to the nearest triangle.
 * Embree starts each query with the given radius (> 0) and shrinks it to
 * the best distance found; CGAL takes no radius (its hint comes from the
 * KD-tree).  warm: each query starts from the previous one's answer, as each
 * engine allows: CGAL takes it as the hint, Embree's radius starts at the
 * distance to the previous answer's triangle.  Distances are computed in
 * double; Embree's single-precision hierarchy culls with a radius rounded
 * up, so the nearest triangle is never culled.  Returns the number of
 * queries that found no triangle (their distance is set to radius). */
long bench_reference_distances(const bench_reference *reference, const double *queries,
                               long n_queries, double radius, int warm,
                               double *distances);

/* NULL is allowed. */
void bench_reference_destroy(bench_reference *reference);

const char *bench_engine_name(bench_engine engine);

#ifdef __cplusplus
}
#endif

#endif
