/*
 * surface.c - building and querying an ng_surface: validation, edge
 * connectivity, then normals.c, patch.c and bvh.c in that order.
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"

ng_surface_config ng_surface_config_default(void)
{
    ng_surface_config c;
    c.model = NG_MODEL_NAGATA;
    c.normals = NG_NORMALS_JET;
    c.boundary = NG_BOUNDARY_EXTRAPOLATE;
    c.crease_edges = NG_CREASE_STRAIGHT;
    c.feature_angle = 60;
    c.flip_normals = 0;
    c.max_tangent_ratio = 0.5;
    c.max_coeff_ratio = 1.0;
    c.max_arc_ratio = 4.0;
    c.zero_area_tol = 1e-12;
    c.extrusion_tol = 1e-5;
    c.orient_consistently = 0;
    return c;
}

static int config_is_valid(const ng_surface_config *c)
{
    return c->model >= NG_MODEL_NAGATA && c->model <= NG_MODEL_ARC
        && c->normals >= NG_NORMALS_ANGLE && c->normals <= NG_NORMALS_JET
        && c->boundary >= NG_BOUNDARY_EXTRAPOLATE && c->boundary <= NG_BOUNDARY_ONE_SIDED
        && c->crease_edges >= NG_CREASE_STRAIGHT && c->crease_edges <= NG_CREASE_TANGENT
        && c->feature_angle >= 0 && c->feature_angle <= 180
        && c->max_tangent_ratio >= 0 && c->max_tangent_ratio < 1
        && c->max_coeff_ratio > 0 && isfinite(c->max_coeff_ratio)
        && c->max_arc_ratio >= 1 && isfinite(c->max_arc_ratio)
        && c->zero_area_tol >= 0 && c->zero_area_tol < 1
        && c->extrusion_tol >= 0 && c->extrusion_tol < 1e-2;
}

void ng_surface_destroy(ng_surface *s)
{
    if (!s)
    {
        return;
    }
    free(s->points);
    free(s->tris);
    free(s->corner_normals);
    free(s->corner_normal);
    free(s->normals);
    free(s->tri_edges);
    free(s->neighbours);
    free(s->edge_flags);
    free(s->edge_c);
    free(s->point_on_boundary);
    free(s->coeff);
    free(s->edge_h);
    free(s->net);
    free(s->flat_normal);
    free(s->boxes);
    free(s->size);
    free(s->nodes);
    free(s->tests);
    free(s->recs);
    free(s->slot);
    free(s);
}

static ng_status validate_points(const ng_surface_input *in, long *bad)
{
    for (size_t i = 0; i < 3*in->n_points; ++i)
    {
        if (!isfinite(in->points[i]))
        {
            *bad = (long)(i/3);
            return NG_ERR_NONFINITE;
        }
    }
    return NG_OK;
}

int ng_triangle_zero_area(const double a[3], const double b[3],
                          const double c[3], double zero_area_tol)
{
    double ab[3], ac[3], bc[3], n[3];
    ng_sub(b, a, ab);
    ng_sub(c, a, ac);
    ng_sub(c, b, bc);
    ng_cross(ab, ac, n);
    double longest2 = fmax(ng_dot(ab, ab), fmax(ng_dot(ac, ac), ng_dot(bc, bc)));
    return !(ng_norm(n) > zero_area_tol*longest2);
}

static ng_status validate_triangles(const ng_surface_input *in, double area_tol,
                                    long *bad)
{
    for (size_t t = 0; t < in->n_triangles; ++t)
    {
        const ng_index *v = in->triangles + 3*t;
        for (int k = 0; k < 3; ++k)
        {
            if (v[k] < 0 || (size_t)v[k] >= in->n_points)
            {
                *bad = (long)t;
                return NG_ERR_INDEX;
            }
        }
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]
         || ng_triangle_zero_area(in->points + 3*v[0], in->points + 3*v[1],
                                  in->points + 3*v[2], area_tol))
        {
            *bad = (long)t;
            return NG_ERR_ZERO_AREA;
        }
    }
    return NG_OK;
}

static ng_status validate_usage(const ng_surface_input *in, long *bad)
{
    unsigned char *used = calloc(in->n_points ? in->n_points : 1, 1);
    if (!used)
    {
        return NG_ERR_NOMEM;
    }
    for (size_t i = 0; i < 3*in->n_triangles; ++i)
    {
        used[in->triangles[i]] = 1;
    }
    ng_status st = NG_OK;
    for (size_t i = 0; i < in->n_points; ++i)
    {
        if (!used[i])
        {
            *bad = (long)i;
            st = NG_ERR_UNUSED_POINT;
            break;
        }
    }
    free(used);
    return st;
}

/*
 * Two triangles with the same three points (in any order), found by
 * bucketing the triangles by their smallest point and comparing sorted
 * triples within a bucket.  Runs after validate_usage: indices are valid.
 */
static void sorted_triple(const ng_index *t, ng_index out[3])
{
    ng_index a = t[0], b = t[1], c = t[2], x;
    if (a > b) { x = a; a = b; b = x; }
    if (b > c) { x = b; b = c; c = x; }
    if (a > b) { x = a; a = b; b = x; }
    out[0] = a;
    out[1] = b;
    out[2] = c;
}

static ng_status validate_distinct(const ng_surface_input *in, long *bad, long *other)
{
    size_t nt = in->n_triangles, np = in->n_points;
    size_t *start = calloc(np + 1, sizeof *start);
    size_t *bucket = malloc(nt*sizeof *bucket);
    ng_status st = NG_OK;
    if (!start || !bucket)
    {
        st = NG_ERR_NOMEM;
        goto done;
    }
    for (size_t t = 0; t < nt; ++t)
    {
        ng_index key[3];
        sorted_triple(in->triangles + 3*t, key);
        start[key[0] + 1]++;
    }
    for (size_t i = 0; i < np; ++i)
    {
        start[i + 1] += start[i];
    }
    for (size_t t = 0; t < nt; ++t)
    {
        ng_index key[3];
        sorted_triple(in->triangles + 3*t, key);
        bucket[start[key[0]]++] = t;
    }
    /* start[i] now ends bucket i; bucket i begins where bucket i - 1 ends */
    for (size_t i = 0, begin = 0; i < np && st == NG_OK; begin = start[i++])
    {
        for (size_t j = begin; j < start[i] && st == NG_OK; ++j)
        {
            ng_index a[3];
            sorted_triple(in->triangles + 3*bucket[j], a);
            for (size_t k = begin; k < j; ++k)
            {
                ng_index b[3];
                sorted_triple(in->triangles + 3*bucket[k], b);
                if (a[1] == b[1] && a[2] == b[2])
                {
                    /* report the later triangle as the duplicate */
                    size_t first = bucket[k] < bucket[j] ? bucket[k] : bucket[j];
                    size_t second = bucket[k] < bucket[j] ? bucket[j] : bucket[k];
                    *bad = (long)second;
                    *other = (long)first;
                    st = NG_ERR_DUPLICATE;
                    break;
                }
            }
        }
    }
done:
    free(start);
    free(bucket);
    return st;
}

/* Half-edge h of a triangle runs from tris[h] to the triangle's next point. */
static ng_index half_edge_end(const ng_surface *s, size_t h)
{
    return s->tris[3*(h/3) + (h%3 + 1)%3];
}

/* The half-edges bucketed by their smaller vertex, in compressed rows: the
 * half-edges of bucket i are bucket[start[i] .. start[i + 1]).  Sets every
 * tri_edges and neighbours entry to -1 on the way. */
static ng_status bucket_half_edges(ng_surface *s, size_t *start, size_t *bucket)
{
    size_t np = s->n_points, nh = 3*s->n_tris;
    for (size_t h = 0; h < nh; ++h)
    {
        ng_index a = s->tris[h], b = half_edge_end(s, h);
        start[(a < b ? a : b) + 1]++;
        s->tri_edges[h] = -1;
        s->neighbours[h] = -1;
    }
    for (size_t i = 0; i < np; ++i)
    {
        start[i + 1] += start[i];
    }
    size_t *fill = malloc((np + 1)*sizeof *fill);
    if (!fill)
    {
        return NG_ERR_NOMEM;
    }
    memcpy(fill, start, (np + 1)*sizeof *fill);
    for (size_t h = 0; h < nh; ++h)
    {
        ng_index a = s->tris[h], b = half_edge_end(s, h);
        bucket[fill[a < b ? a : b]++] = h;
    }
    free(fill);
    return NG_OK;
}

/* Edge number e for the half-edge bucket[j] and its mates among the later
 * half-edges of its bucket (which ends at bucket[end]): the half-edges on
 * the same two points, made neighbours.  A second mate is non-manifold; a
 * mate running the same way is an orientation error when strict. */
static ng_status match_half_edge(ng_surface *s, const size_t *bucket, size_t j,
                                 size_t end, ng_index e, int strict,
                                 long *bad, long *other)
{
    size_t h = bucket[j];
    ng_index a = s->tris[h], b = half_edge_end(s, h);
    s->tri_edges[h] = e;
    int mates = 0;
    for (size_t k = j + 1; k < end; ++k)
    {
        size_t g = bucket[k];
        ng_index c = s->tris[g], d = half_edge_end(s, g);
        if (!((c == a && d == b) || (c == b && d == a)))
        {
            continue;
        }
        if (++mates > 1)
        {
            *bad = (long)(g/3);
            *other = (long)(h/3);
            return NG_ERR_NONMANIFOLD;
        }
        if (c == a && strict)
        {
            *bad = (long)(g/3);
            *other = (long)(h/3);
            return NG_ERR_ORIENTATION;
        }
        s->tri_edges[g] = e;
        s->neighbours[h] = (ng_index)(g/3);
        s->neighbours[g] = (ng_index)(h/3);
    }
    return NG_OK;
}

/* The edge flags, the edge coefficients (zero) and the boundary marks:
 * a half-edge without a neighbour is an open boundary edge, and both its
 * points are boundary points. */
static ng_status mark_boundary(ng_surface *s)
{
    size_t n_edges = s->n_edges, nh = 3*s->n_tris;
    s->edge_flags = calloc(n_edges ? n_edges : 1, 1);
    s->edge_c = calloc(3*(n_edges ? n_edges : 1), sizeof *s->edge_c);
    s->point_on_boundary = calloc(s->n_points, 1);
    if (!s->edge_flags || !s->edge_c || !s->point_on_boundary)
    {
        return NG_ERR_NOMEM;
    }
    for (size_t h = 0; h < nh; ++h)
    {
        if (s->neighbours[h] < 0)
        {
            s->edge_flags[s->tri_edges[h]] |= NG_EDGE_BOUNDARY;
            s->point_on_boundary[s->tris[h]] = 1;
            s->point_on_boundary[half_edge_end(s, h)] = 1;
        }
    }
    return NG_OK;
}

/*
 * Edges from half-edges without sorting: half-edges are bucketed by their
 * smaller vertex (compressed rows), then matched within the bucket.  An edge
 * with more than two half-edges is non-manifold; two half-edges running the
 * same way mean the two triangles are oriented inconsistently (unless
 * !strict: then they are made neighbours, for orient_consistently).
 */
static ng_status build_edges(ng_surface *s, int strict, long *bad, long *other)
{
    size_t nt = s->n_tris, np = s->n_points, nh = 3*nt;
    ng_status st = NG_OK;
    size_t *start = calloc(np + 1, sizeof *start);
    size_t *bucket = malloc(nh*sizeof *bucket);
    s->tri_edges = malloc(nh*sizeof *s->tri_edges);
    s->neighbours = malloc(nh*sizeof *s->neighbours);
    if (!start || !bucket || !s->tri_edges || !s->neighbours)
    {
        st = NG_ERR_NOMEM;
        goto done;
    }
    if ((st = bucket_half_edges(s, start, bucket)) != NG_OK)
    {
        goto done;
    }

    size_t n_edges = 0;
    for (size_t i = 0; i < np; ++i)
    {
        for (size_t j = start[i]; j < start[i + 1]; ++j)
        {
            if (s->tri_edges[bucket[j]] >= 0)
            {
                continue;
            }
            st = match_half_edge(s, bucket, j, start[i + 1], (ng_index)n_edges,
                                 strict, bad, other);
            if (st != NG_OK)
            {
                goto done;
            }
            ++n_edges;
        }
    }
    s->n_edges = n_edges;
    st = mark_boundary(s);

done:
    free(start);
    free(bucket);
    return st;
}

static void free_edges(ng_surface *s)
{
    free(s->tri_edges);
    free(s->neighbours);
    free(s->edge_flags);
    free(s->edge_c);
    free(s->point_on_boundary);
    s->tri_edges = s->neighbours = NULL;
    s->edge_flags = s->point_on_boundary = NULL;
    s->edge_c = NULL;
}

/* Does neighbour u run along side k of triangle t in the same direction
 * (both triangles then disagree in orientation)? */
static int same_direction(const ng_surface *s, size_t t, int k, ng_index u)
{
    ng_index a = s->tris[3*t + k], b = s->tris[3*t + (k + 1)%3];
    for (int m = 0; m < 3; ++m)
    {
        if (s->tris[3*u + m] == a && s->tris[3*u + (m + 1)%3] == b)
        {
            return 1;
        }
    }
    return 0;
}

/* Twice the area of triangle t: |(x1 - x0) x (x2 - x0)|. */
static double triangle_area2(const ng_surface *s, size_t t)
{
    double e1[3], e2[3], n[3];
    ng_sub(s->points + 3*s->tris[3*t + 1], s->points + 3*s->tris[3*t], e1);
    ng_sub(s->points + 3*s->tris[3*t + 2], s->points + 3*s->tris[3*t], e2);
    ng_cross(e1, e2, n);
    return ng_norm(n);
}

/* The flip bits of the connected piece of triangle seed, by a breadth-first
 * walk appending its triangles to queue from *tail: flip[u] = flip[t] xor
 * (u and t run the same way along their edge); a triangle reached with
 * both bits is a Moebius strip (NG_ERR_ORIENTATION).  The bits are then
 * inverted if the flipped triangles hold the larger area. */
static ng_status orient_piece(const ng_surface *s, size_t seed, signed char *flip,
                              size_t *queue, size_t *tail, long *bad, long *other)
{
    size_t piece = *tail, head = *tail;
    double kept = 0, flipped = 0;
    flip[seed] = 0;
    queue[(*tail)++] = seed;
    while (head < *tail)
    {
        size_t t = queue[head++];
        *(flip[t] ? &flipped : &kept) += triangle_area2(s, t);
        for (int k = 0; k < 3; ++k)
        {
            ng_index u = s->neighbours[3*t + k];
            if (u < 0)
            {
                continue;
            }
            signed char want = (signed char)(flip[t] ^ same_direction(s, t, k, u));
            if (flip[u] < 0)
            {
                flip[u] = want;
                queue[(*tail)++] = (size_t)u;
            }
            else if (flip[u] != want)
            {
                *bad = (long)u;
                *other = (long)t;
                return NG_ERR_ORIENTATION;
            }
        }
    }
    if (flipped > kept)
    {
        for (size_t q = piece; q < *tail; ++q)
        {
            flip[queue[q]] ^= 1;
        }
    }
    return NG_OK;
}

/*
 * Consistent orientation (config.orient_consistently), on edges built with
 * strict = 0.  A breadth-first walk over each connected piece gives every
 * triangle a flip bit relative to the piece's first triangle: crossing an
 * edge both triangles run the same way toggles it.  A triangle reached with
 * both bits cannot be oriented (Moebius).  The piece then keeps the
 * orientation of the larger area (its first triangle's on a tie), and the
 * flipped triangles have two points swapped; the edges are built again.
 */
static ng_status orient_consistently(ng_surface *s, size_t *n_flipped, long *bad, long *other)
{
    size_t nt = s->n_tris;
    signed char *flip = malloc(nt);
    size_t *queue = malloc(nt*sizeof *queue);
    ng_status st = NG_OK;
    *n_flipped = 0;
    if (!flip || !queue)
    {
        st = NG_ERR_NOMEM;
        goto done;
    }
    memset(flip, -1, nt);
    size_t tail = 0;
    for (size_t seed = 0; seed < nt; ++seed)
    {
        if (flip[seed] < 0
         && (st = orient_piece(s, seed, flip, queue, &tail, bad, other)) != NG_OK)
        {
            goto done;
        }
    }
    for (size_t t = 0; t < nt; ++t)
    {
        if (flip[t])
        {
            ng_index x = s->tris[3*t + 1];
            s->tris[3*t + 1] = s->tris[3*t + 2];
            s->tris[3*t + 2] = x;
            ++*n_flipped;
        }
    }
    if (*n_flipped)
    {
        free_edges(s);
        st = build_edges(s, 1, bad, other);
    }
done:
    free(flip);
    free(queue);
    return st;
}

void ng_points_box(const ng_surface *s, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; ++k)
    {
        lo[k] = HUGE_VAL;
        hi[k] = -HUGE_VAL;
    }
    for (size_t i = 0; i < s->n_points; ++i)
    {
        for (int k = 0; k < 3; ++k)
        {
            lo[k] = fmin(lo[k], s->points[3*i + k]);
            hi[k] = fmax(hi[k], s->points[3*i + k]);
        }
    }
}

static void compute_info(ng_surface *s)
{
    ng_surface_info *info = &s->info;
    double lo[3], hi[3];
    ng_points_box(s, lo, hi);
    double diag[3];
    ng_sub(hi, lo, diag);
    info->bbox_diagonal = ng_norm(diag);
    memcpy(info->bbox_lo, lo, sizeof lo);
    memcpy(info->bbox_hi, hi, sizeof hi);

    double sum = 0;
    size_t count = 0;
    for (size_t h = 0; h < 3*s->n_tris; ++h)
    {
        /* each interior edge is met twice, from both sides: weights agree */
        const double *a = s->points + 3*s->tris[h];
        const double *b = s->points + 3*s->tris[3*(h/3) + (h%3 + 1)%3];
        double d[3];
        ng_sub(b, a, d);
        sum += ng_norm(d);
        ++count;
    }
    info->mean_edge_length = count ? sum/count : 0;
    info->n_edges = s->n_edges;
    info->n_boundary_edges = info->n_crease_edges = info->n_guarded_edges = 0;
    for (size_t e = 0; e < s->n_edges; ++e)
    {
        info->n_boundary_edges += (s->edge_flags[e] & NG_EDGE_BOUNDARY) != 0;
        info->n_crease_edges += (s->edge_flags[e] & NG_EDGE_CREASE) != 0;
        info->n_guarded_edges += (s->edge_flags[e] & NG_EDGE_GUARDED) != 0;
    }
    memcpy(info->extrusion, s->extrusion, sizeof info->extrusion);
    info->n_extruded_triangles = s->n_extruded;
}

/* The arguments and the input: sizes within the index type, the config
 * valid, point normals when they are to be used, then the points, the
 * triangles, the use of every point and distinct triangles (the first
 * failure, with the items it names in info). */
static ng_status validate_input(const ng_surface_input *in, ng_surface **out,
                                const ng_surface_config *cfg, ng_surface_info *info)
{
    ng_status st;
    if (!out || !in || !in->points || !in->triangles || in->n_points == 0
     || in->n_triangles == 0
     || in->n_points > (size_t)INT32_MAX || !config_is_valid(cfg)
     || (cfg->normals == NG_NORMALS_SUPPLIED && !in->point_normals))
    {
        return NG_ERR_INVALID;
    }
    if (in->n_triangles > NG_MAX_TRIANGLES)
    {
        return NG_ERR_TOO_LARGE;
    }
    if ((st = validate_points(in, &info->bad_item)) != NG_OK
     || (st = validate_triangles(in, cfg->zero_area_tol, &info->bad_item)) != NG_OK
     || (st = validate_usage(in, &info->bad_item)) != NG_OK
     || (st = validate_distinct(in, &info->bad_item, &info->other_item)) != NG_OK)
    {
        return st;
    }
    return NG_OK;
}

/* A new surface holding copies of the input's points and triangles (the
 * caller keeps its arrays); NULL in *out only when it could not be
 * allocated at all. */
static ng_status copy_input(const ng_surface_input *in, const ng_surface_config *cfg,
                            ng_surface **out)
{
    ng_surface *s = *out = calloc(1, sizeof *s);
    if (!s)
    {
        return NG_ERR_NOMEM;
    }
    s->config = *cfg;
    s->n_points = in->n_points;
    s->n_tris = in->n_triangles;
    s->points = ng_query_alloc(3*s->n_points*sizeof *s->points);
    s->tris = ng_query_alloc(3*s->n_tris*sizeof *s->tris);
    if (!s->points || !s->tris)
    {
        return NG_ERR_NOMEM;
    }
    memcpy(s->points, in->points, 3*s->n_points*sizeof *s->points);
    memcpy(s->tris, in->triangles, 3*s->n_tris*sizeof *s->tris);
    return NG_OK;
}

/* The arrays of the patches, the arc model's handles and nets, and the
 * search boxes, before ng_build_patches fills them. */
static ng_status allocate_patches(ng_surface *s)
{
    int arc = s->config.model == NG_MODEL_ARC;
    s->coeff_stride = arc ? 30 : 18;
    s->coeff = ng_query_alloc(s->coeff_stride*s->n_tris*sizeof *s->coeff);
    if (arc)
    {
        s->edge_h = malloc(6*(s->n_edges ? s->n_edges : 1)*sizeof *s->edge_h);
        s->net = malloc(30*s->n_tris*sizeof *s->net);
        if (!s->edge_h || !s->net)
        {
            return NG_ERR_NOMEM;
        }
    }
    s->flat_normal = malloc(3*s->n_tris*sizeof *s->flat_normal);
    s->boxes = malloc(6*s->n_tris*sizeof *s->boxes);
    s->size = malloc(s->n_tris*sizeof *s->size);
    if (!s->coeff || !s->flat_normal || !s->boxes || !s->size)
    {
        return NG_ERR_NOMEM;
    }
    return NG_OK;
}

/* Once the patches are built the corner normals serve only
 * ng_surface_corner_normal: each corner keeps the index of its normal among
 * the distinct normals of its point (bitwise equal ones shared), about 12
 * bytes per triangle and 24 per point instead of 72 per triangle. */
static ng_status compact_corner_normals(ng_surface *s)
{
    size_t nc = 3*s->n_tris, n = 0;
    s->corner_normal = malloc((nc ? nc : 1)*sizeof *s->corner_normal);
    double *normals = malloc((nc ? nc : 1)*3*sizeof *normals);
    int64_t *head = malloc((s->n_points ? s->n_points : 1)*sizeof *head);
    int64_t *next = malloc((nc ? nc : 1)*sizeof *next);
    if (!s->corner_normal || !normals || !head || !next)
    {
        free(normals);
        free(head);
        free(next);
        return NG_ERR_NOMEM;
    }
    for (size_t v = 0; v < s->n_points; ++v)
    {
        head[v] = -1;
    }
    for (size_t c = 0; c < nc; ++c)
    {
        const double *nv = s->corner_normals + 3*c;
        ng_index v = s->tris[c];
        int64_t j = head[v];
        while (j >= 0 && memcmp(normals + 3*j, nv, 3*sizeof *nv) != 0)
        {
            j = next[j];
        }
        if (j < 0)
        {
            j = (int64_t)n++;
            memcpy(normals + 3*j, nv, 3*sizeof *nv);
            next[j] = head[v];
            head[v] = j;
        }
        s->corner_normal[c] = (uint32_t)j;
    }
    free(head);
    free(next);
    free(s->corner_normals);
    s->corner_normals = NULL;
    s->n_normals = n;
    s->normals = realloc(normals, (n ? n : 1)*3*sizeof *normals);
    if (!s->normals)
    {
        s->normals = normals;
    }
    return NG_OK;
}

/* The build in its order: edges (strict unless the triangles are to be
 * oriented), the orientation, the corner normals, the patches and the
 * BVH.  Failures name their items in info. */
static ng_status build_surface(ng_surface *s, const ng_surface_input *in,
                               size_t *n_flipped, ng_surface_info *info)
{
    const ng_surface_config *cfg = &s->config;
    ng_status st;
    if ((st = build_edges(s, !cfg->orient_consistently, &info->bad_item,
                          &info->other_item)) != NG_OK
     || (cfg->orient_consistently
      && (st = orient_consistently(s, n_flipped, &info->bad_item,
                                   &info->other_item)) != NG_OK)
     || (st = ng_build_corner_normals(s, in->point_normals, &info->bad_item)) != NG_OK
     || (st = allocate_patches(s)) != NG_OK)
    {
        return st;
    }
    ng_build_patches(s);
    if ((st = ng_bvh_build(s)) != NG_OK)
    {
        return st;
    }
    return compact_corner_normals(s);
}

ng_status ng_surface_build(const ng_surface_input *in,
                           const ng_surface_config *config,
                           ng_surface **out, ng_surface_info *info)
{
    ng_surface_info local;
    memset(&local, 0, sizeof local);
    local.bad_item = -1;
    local.other_item = -1;
    ng_status st = NG_OK;
    ng_surface *s = NULL;

    if (out)
    {
        *out = NULL;
    }
    ng_surface_config cfg = config ? *config : ng_surface_config_default();
    size_t n_flipped = 0;
    if ((st = validate_input(in, out, &cfg, &local)) != NG_OK
     || (st = copy_input(in, &cfg, &s)) != NG_OK
     || (st = build_surface(s, in, &n_flipped, &local)) != NG_OK)
    {
        goto done;
    }
    compute_info(s);
    local = s->info;
    local.bad_item = -1;
    local.other_item = -1;
    local.n_flipped_triangles = n_flipped;

done:
    local.status = st;
    if (st != NG_OK)
    {
        ng_surface_destroy(s);
        s = NULL;
    }
    else
    {
        s->info = local;
        *out = s;
    }
    if (info)
    {
        *info = local;
    }
    return st;
}

size_t ng_surface_n_points(const ng_surface *s)
{
    return s->n_points;
}

size_t ng_surface_n_triangles(const ng_surface *s)
{
    return s->n_tris;
}

const ng_surface_config *ng_surface_get_config(const ng_surface *s)
{
    return &s->config;
}

const ng_surface_info *ng_surface_get_info(const ng_surface *s)
{
    return &s->info;
}

size_t ng_surface_bytes(const ng_surface *s)
{
    size_t nt = s->n_tris, np = s->n_points, ne = s->n_edges;
    return sizeof *s
        + np*(3*sizeof(double) + 1)
        + nt*(3*sizeof(ng_index)*3 + 3*sizeof(uint32_t) + s->coeff_stride*sizeof(double)
              + sizeof(ng_patch_test) + sizeof(ng_patch_rec) + sizeof(ng_index))
        + ne*(1 + 3*sizeof(double))
        + (s->net ? nt*30*sizeof(double) + ne*6*sizeof(double) : 0)
        + s->n_nodes*sizeof(ng_bvh_node)
        + s->n_normals*3*sizeof(double);
}

const double *ng_surface_point(const ng_surface *s, ng_index p)
{
    return s->points + 3*(size_t)p;
}

void ng_surface_triangle(const ng_surface *s, ng_index t, ng_index idx[3])
{
    memcpy(idx, s->tris + 3*t, 3*sizeof *idx);
}

void ng_surface_corner_normal(const ng_surface *s, ng_index t, int k,
                              double normal[3])
{
    memcpy(normal, s->normals + 3*(size_t)s->corner_normal[3*(size_t)t + k],
           3*sizeof *normal);
}

ng_index ng_surface_neighbour(const ng_surface *s, ng_index t, int k, int *crease)
{
    if (crease)
    {
        *crease = (s->edge_flags[s->tri_edges[3*t + k]] & NG_EDGE_CREASE) != 0;
    }
    return s->neighbours[3*t + k];
}

void ng_surface_edge_coeff(const ng_surface *s, ng_index t, int k, double c[3])
{
    memcpy(c, s->edge_c + 3*s->tri_edges[3*t + k], 3*sizeof *c);
}

double ng_surface_length_scale(const ng_surface *s)
{
    return s->info.mean_edge_length;
}
