/*
 * bvh.c - bounding-volume hierarchy over the patches' control-net boxes, the
 * patch tests and records a query reads, and the candidate test and lower
 * bound shared with the brute-force reference.
 *
 * Build: top-down; a node is split by the binned surface-area heuristic
 * over its box centres (split_sah), by the median along the longest axis of
 * their extent where that finds no split (quickselect), into leaves of at
 * most NG_LEAF_SIZE patches; O(n log n) overall.  Stored compactly: the
 * binary tree is collapsed into NG_WIDTH-wide nodes, each holding its
 * children's boxes (two cache lines, single precision in a frame local to
 * the surface, rounded outward, laid out so that one query tests the four
 * at once); the patch tests (separating axes as 16-bit integers, four
 * lanes, and the corners' points; a patch's box is its leaf's) and
 * records follow the leaf order, so a leaf's patches are contiguous.
 * Single-precision distances are widened by a margin (ng_reach) so that no
 * patch the exact test keeps is pruned.  The
 * hierarchy stores no radius: a query pads by its own radius.
 */
#define _DEFAULT_SOURCE /* posix_memalign, madvise */
#include <float.h>
#include <stdlib.h>
#include <string.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "internal.h"

void *ng_query_alloc(size_t bytes)
{
    const size_t huge = (size_t)2 << 20;
    void *p = NULL;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= 2*huge)
    {
        size_t rounded = (bytes + huge - 1)/huge*huge;
        if (posix_memalign(&p, huge, rounded) != 0)
        {
            return NULL;
        }
        madvise(p, rounded, MADV_HUGEPAGE); /* advice: ignored where refused */
        return p;
    }
#endif
    return posix_memalign(&p, 64, bytes ? bytes : 1) == 0 ? p : NULL;
}

#define NG_LEAF_SIZE 4
#define NG_STACK_DEPTH 128

static double centre(const ng_surface *s, ng_index t, int axis)
{
    return s->boxes[6*t + axis] + s->boxes[6*t + 3 + axis];
}

/* Partially order idx[0..n) so that idx[k] has the k-th smallest centre. */
static void quickselect(const ng_surface *s, ng_index *idx, size_t n, size_t k,
                        int axis)
{
    size_t lo = 0, hi = n - 1;
    while (lo < hi)
    {
        double pivot = centre(s, idx[lo + (hi - lo)/2], axis);
        size_t i = lo, j = hi;
        while (i <= j)
        {
            while (centre(s, idx[i], axis) < pivot) ++i;
            while (centre(s, idx[j], axis) > pivot) --j;
            if (i <= j)
            {
                ng_index tmp = idx[i];
                idx[i] = idx[j];
                idx[j] = tmp;
                ++i;
                if (j == 0) break;
                --j;
            }
        }
        if (k <= j) hi = j;
        else if (k >= i) lo = i;
        else break;
    }
}

/* A node of the build: a range of order[] and its box. */
typedef struct build_node
{
    double lo[3], hi[3];
    ng_index first;
    ng_index count;
} build_node;

static void node_bounds(const ng_surface *s, const ng_index *order, build_node *node)
{
    for (int i = 0; i < 3; ++i)
    {
        node->lo[i] = HUGE_VAL;
        node->hi[i] = -HUGE_VAL;
    }
    for (ng_index j = node->first; j < node->first + node->count; ++j)
    {
        const double *b = s->boxes + 6*order[j];
        for (int i = 0; i < 3; ++i)
        {
            node->lo[i] = b[i] < node->lo[i] ? b[i] : node->lo[i];
            node->hi[i] = b[3 + i] > node->hi[i] ? b[3 + i] : node->hi[i];
        }
    }
}

#define NG_SAH_BINS 16

static double half_area(const double lo[3], const double hi[3])
{
    double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    return dx*dy + dy*dz + dz*dx;
}

static void grow(double lo[3], double hi[3], const double *box)
{
    for (int i = 0; i < 3; ++i)
    {
        lo[i] = box[i] < lo[i] ? box[i] : lo[i];
        hi[i] = box[3 + i] > hi[i] ? box[3 + i] : hi[i];
    }
}

static int bin_of(double c, double clo, double scale)
{
    int b = (int)((c - clo)*scale);
    return b < 0 ? 0 : (b >= NG_SAH_BINS ? NG_SAH_BINS - 1 : b);
}

/*
 * Binned surface-area heuristic (Wald 2007): the centres' extent along each
 * axis in NG_SAH_BINS bins, each with its count and box; a split between
 * bins costs area(left) n_left + area(right) n_right (the expected number of
 * patches tested by a query that reaches the node, up to a common factor);
 * the cheapest over the axes is taken, and order[] partitioned by it.
 * Returns the count on the left, 0 when no split separates the centres.
 */
static size_t split_sah(const ng_surface *s, ng_index *idx, size_t n,
                        const double clo[3], const double chi[3])
{
    double best = HUGE_VAL, scale[3];
    int best_axis = -1, best_bin = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
        double ext = chi[axis] - clo[axis];
        scale[axis] = ext > 0 ? NG_SAH_BINS/ext : 0;
        if (!(ext > 0))
        {
            continue;
        }
        size_t count[NG_SAH_BINS] = {0};
        double lo[NG_SAH_BINS][3], hi[NG_SAH_BINS][3];
        for (int b = 0; b < NG_SAH_BINS; ++b)
        {
            for (int i = 0; i < 3; ++i)
            {
                lo[b][i] = HUGE_VAL;
                hi[b][i] = -HUGE_VAL;
            }
        }
        for (size_t j = 0; j < n; ++j)
        {
            int b = bin_of(centre(s, idx[j], axis), clo[axis], scale[axis]);
            ++count[b];
            grow(lo[b], hi[b], s->boxes + 6*idx[j]);
        }
        /* right sweep: the cost of the right sides */
        double right_cost[NG_SAH_BINS];
        double rlo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, rhi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
        size_t rn = 0;
        for (int b = NG_SAH_BINS - 1; b > 0; --b)
        {
            double box[6] = {lo[b][0], lo[b][1], lo[b][2], hi[b][0], hi[b][1], hi[b][2]};
            if (count[b])
            {
                grow(rlo, rhi, box);
            }
            rn += count[b];
            right_cost[b] = rn ? half_area(rlo, rhi)*(double)rn : 0;
        }
        double llo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, lhi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
        size_t ln = 0;
        for (int b = 0; b < NG_SAH_BINS - 1; ++b)
        {
            double box[6] = {lo[b][0], lo[b][1], lo[b][2], hi[b][0], hi[b][1], hi[b][2]};
            if (count[b])
            {
                grow(llo, lhi, box);
            }
            ln += count[b];
            if (ln == 0 || ln == n)
            {
                continue;
            }
            double cost = half_area(llo, lhi)*(double)ln + right_cost[b + 1];
            if (cost < best)
            {
                best = cost;
                best_axis = axis;
                best_bin = b;
            }
        }
    }
    if (best_axis < 0)
    {
        return 0;
    }
    size_t i = 0, j = n;
    while (i < j)
    {
        if (bin_of(centre(s, idx[i], best_axis), clo[best_axis], scale[best_axis]) <= best_bin)
        {
            ++i;
        }
        else
        {
            ng_index tmp = idx[i];
            idx[i] = idx[--j];
            idx[j] = tmp;
        }
    }
    return i;
}

/* Top-down splits of order[] into build nodes (binned SAH, the median
 * where it finds no split or the tree is deep) (children of an inner
 * node at first, first + 1; count 0 marks an inner node); returns the count
 * of nodes. */
static size_t split_nodes(const ng_surface *s, ng_index *order, build_node *nodes,
                           size_t cap)
{
    size_t stack[NG_STACK_DEPTH], depth = 0, n_nodes = 1;
    nodes[0].first = 0;
    nodes[0].count = (ng_index)s->n_tris;
    node_bounds(s, order, &nodes[0]);
    stack[depth++] = 0;
    while (depth)
    {
        build_node *node = &nodes[stack[--depth]];
        if (node->count <= NG_LEAF_SIZE)
        {
            continue;
        }
        /* longest axis of the centres' extent */
        double clo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
        double chi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
        for (ng_index j = node->first; j < node->first + node->count; ++j)
        {
            for (int i = 0; i < 3; ++i)
            {
                double c = centre(s, order[j], i);
                clo[i] = c < clo[i] ? c : clo[i];
                chi[i] = c > chi[i] ? c : chi[i];
            }
        }
        int axis = 0;
        for (int i = 1; i < 3; ++i)
        {
            if (chi[i] - clo[i] > chi[axis] - clo[axis])
            {
                axis = i;
            }
        }
        size_t n = (size_t)node->count, half = 0;
        if (depth < NG_STACK_DEPTH/2)
        {
            half = split_sah(s, order + node->first, n, clo, chi);
        }
        if (half == 0 || half == n)
        {
            half = n/2;
            quickselect(s, order + node->first, n, half, axis);
        }

        if (n_nodes + 2 > cap || depth + 2 > NG_STACK_DEPTH)
        {
            continue; /* cannot happen: stay a leaf */
        }
        build_node *left = &nodes[n_nodes], *right = &nodes[n_nodes + 1];
        left->first = node->first;
        left->count = (ng_index)half;
        right->first = node->first + (ng_index)half;
        right->count = node->count - (ng_index)half;
        node_bounds(s, order, left);
        node_bounds(s, order, right);
        node->first = (ng_index)n_nodes;
        node->count = 0;
        stack[depth++] = n_nodes;
        stack[depth++] = n_nodes + 1;
        n_nodes += 2;
    }
    return n_nodes;
}

/* A box coordinate in the local frame, rounded down (dir < 0) or up by one
 * float step beyond the double rounding, and by pad. */
static float outward(double x, double pad, int dir)
{
    float f = (float)(dir < 0 ? x - pad : x + pad);
    return nextafterf(f, dir < 0 ? -HUGE_VALF : HUGE_VALF);
}

/* The outward rounding of the hierarchy's boxes and tests (with a float
 * step): 1e-7 of the surface's extent. */
static double local_pad(const ng_surface *s)
{
    return 1e-7*s->extent;
}

/* The children of the wide node over inner build node i: its two
 * children, then, while fewer than NG_WIDTH, the inner child of largest box
 * area replaced by its own two children; returns their count. */
static int wide_children(const build_node *b, size_t i, size_t kids[NG_WIDTH])
{
    int n = 2;
    kids[0] = (size_t)b[i].first;
    kids[1] = (size_t)b[i].first + 1;
    while (n < NG_WIDTH)
    {
        int pick = -1;
        double area = -1;
        for (int c = 0; c < n; ++c)
        {
            const build_node *k = &b[kids[c]];
            if (k->count == 0 && half_area(k->lo, k->hi) > area)
            {
                pick = c;
                area = half_area(k->lo, k->hi);
            }
        }
        if (pick < 0)
        {
            break;
        }
        size_t k = kids[pick];
        kids[pick] = (size_t)b[k].first;
        kids[n++] = (size_t)b[k].first + 1;
    }
    return n;
}

/* Fill the wide node over build node i: its children's boxes rounded
 * outward into the local frame, their references (inner ones numbered by
 * inner_of), empty slots beyond; the inner children are pushed on stack. */
static void fill_node(const ng_surface *s, const build_node *b, size_t i,
                      const ng_index *inner_of, double pad, ng_bvh_node *node,
                      size_t *stack, size_t *depth)
{
    size_t kids[NG_WIDTH];
    int n = wide_children(b, i, kids);
    memset(node, 0, sizeof *node);
    for (int c = 0; c < NG_WIDTH; ++c)
    {
        for (int a = 0; a < 3; ++a)
        {
            node->lo[a][c] = HUGE_VALF;
            node->hi[a][c] = -HUGE_VALF;
        }
        node->child[c] = NG_LEAF_REF(0, 0); /* an empty leaf, should a query reach it */
    }
    for (int c = 0; c < n; ++c)
    {
        const build_node *k = &b[kids[c]];
        for (int a = 0; a < 3; ++a)
        {
            node->lo[a][c] = outward(k->lo[a] - s->origin[a], pad, -1);
            node->hi[a][c] = outward(k->hi[a] - s->origin[a], pad, 1);
        }
        if (k->count == 0)
        {
            node->child[c] = inner_of[kids[c]];
            stack[(*depth)++] = kids[c];
        }
        else
        {
            node->child[c] = NG_LEAF_REF(k->first, k->count);
        }
    }
}

/*
 * The compact hierarchy from the binary build nodes: NG_WIDTH-wide inner
 * nodes (each binary node's two children expanded, largest box first, until
 * there are NG_WIDTH: half the levels, so half the dependent loads of a
 * query) in depth-first (pre-)order, each holding its children's boxes in
 * single precision in the frame of the surface's box centre (rounded
 * outward by a step and by 1e-7 of the surface's extent, so a
 * single-precision box holds the double one and a query's own rounding of
 * p - origin cannot prune a patch the brute-force test keeps); leaves as
 * references into the records.
 */
static ng_status compact(ng_surface *s, const build_node *b, ng_index *inner_of)
{
    for (int i = 0; i < 3; ++i)
    {
        s->root_lo[i] = b[0].lo[i];
        s->root_hi[i] = b[0].hi[i];
        s->origin[i] = 0.5*(b[0].lo[i] + b[0].hi[i]);
        s->extent = fmax(s->extent, b[0].hi[i] - b[0].lo[i]);
    }
    double pad = local_pad(s);
    if (b[0].count != 0)
    {
        s->root = NG_LEAF_REF(b[0].first, b[0].count);
        s->n_nodes = 0;
        return NG_OK;
    }
    /* number the wide nodes depth first */
    size_t stack[NG_QUERY_STACK], depth = 0, n = 0;
    stack[depth++] = 0;
    while (depth)
    {
        size_t i = stack[--depth], kids[NG_WIDTH];
        inner_of[i] = (ng_index)n++;
        int nk = wide_children(b, i, kids);
        for (int c = nk - 1; c >= 0; --c)
        {
            if (b[kids[c]].count == 0)
            {
                stack[depth++] = kids[c];
            }
        }
    }
    s->n_nodes = n;
    s->root = 0;
    s->nodes = ng_query_alloc(n*sizeof *s->nodes);
    if (!s->nodes)
    {
        return NG_ERR_NOMEM;
    }
    depth = 0;
    stack[depth++] = 0;
    while (depth)
    {
        size_t i = stack[--depth];
        fill_node(s, b, i, inner_of, pad, &s->nodes[inner_of[i]], stack, &depth);
    }
    return NG_OK;
}

/*
 * A bound on the distance of patch t from its flat triangle.  The Nagata
 * patch is x = y - (c1 b1 b2 + c2 b2 b3 + c3 b1 b3), y the flat triangle's
 * point at the same barycentrics (b1, b2, b3) = (1 - eta, eta - zeta, zeta):
 * each product is at most 1/4 and their sum at most 1/3, so |x - y| <=
 * min(max|c_k|/3, sum|c_k|/4).  A Bezier net (the arc model's cubic) with
 * points P_i holds x = sum B_i P_i and y = sum B_i Q_i with Q_i the flat
 * triangle's points at the same places of the net (linear precision), so
 * |x - y| <= max |P_i - Q_i|.  Widened by 1e-12 of itself against the
 * round-off of the bound.
 */
static double deviation(const ng_surface *s, ng_index t, double cp[10][3], int n_cp)
{
    double dev = 0;
    if (n_cp == 10)
    {
        for (int k = 0; k < 3; ++k)
        {
            const double *a = cp[k], *b = cp[(k + 1)%3];
            for (int j = 0; j < 2; ++j)
            {
                double w = (j + 1)/3.0, q[3], d[3];
                for (int i = 0; i < 3; ++i)
                {
                    q[i] = a[i] + w*(b[i] - a[i]);
                }
                ng_sub(cp[3 + 2*k + j], q, d);
                dev = fmax(dev, ng_norm(d));
            }
        }
        double g[3], d[3];
        for (int i = 0; i < 3; ++i)
        {
            g[i] = (cp[0][i] + cp[1][i] + cp[2][i])/3;
        }
        ng_sub(cp[9], g, d);
        dev = fmax(dev, ng_norm(d));
    }
    else
    {
        double cmax = 0, csum = 0;
        for (int k = 0; k < 3; ++k)
        {
            double c = ng_norm(s->edge_c + 3*s->tri_edges[3*t + k]);
            cmax = fmax(cmax, c);
            csum += c;
        }
        dev = fmin(cmax/3, csum/4);
    }
    return dev*(1 + 1e-12);
}

/*
 * The test data of patch t: the separating axes of the paper's test
 * between the control net's convex hull, which contains the patch, and a
 * ball: the flat triangle's normal and its three in-plane edge normals
 * (the coordinate axes, the box test, are left to the leaf's box: these
 * four prune nearly all the box would), with the hull's interval
 * [min cp.a, max cp.a] along each.  In the local frame, in single
 * precision: each axis is rounded first, and the interval is that of the
 * rounded axis (computed in double, then rounded outward), so the test on
 * the stored axis is exact but for the query's own rounding.
 */
static void fill_test(const ng_surface *s, ng_index t, double pad, ng_patch_test *r)
{
    double cp[10][3];
    int n_cp = ng_patch_net(s, t, cp);
    for (int k = 0; k < 3; ++k)
    {
        r->corner[k] = s->tris[3*(size_t)t + k];
    }
    r->tri = t;
    for (int k = 0; k < n_cp; ++k)
    {
        ng_to_local(s, cp[k], cp[k]);
    }
    double axis[4][3];
    memcpy(axis[0], s->flat_normal + 3*t, sizeof axis[0]);
    for (int k = 0; k < 3; ++k)
    {
        double e[3];
        ng_sub(cp[(k + 1)%3], cp[k], e);
        ng_cross(e, axis[0], axis[1 + k]);
        ng_normalise(axis[1 + k]);
    }
    for (int a = 0; a < 4; ++a)
    {
        double rounded[3];
        for (int i = 0; i < 3; ++i)
        {
            r->axis[i][a] = (int16_t)lround(NG_AXIS_SCALE*axis[a][i]);
            rounded[i] = r->axis[i][a];
        }
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (int k = 0; k < n_cp; ++k)
        {
            double x = ng_dot(cp[k], rounded);
            lo = x < lo ? x : lo;
            hi = x > hi ? x : hi;
        }
        r->axis_lo[a] = outward(lo, NG_AXIS_SCALE*pad, -1);
        r->axis_hi[a] = outward(hi, NG_AXIS_SCALE*pad, 1);
    }
}



/* The record of patch t: the figures of the Newton tolerance and of the
 * bound before Newton. */
static void fill_rec(const ng_surface *s, ng_index t, ng_patch_rec *r)
{
    double cp[10][3];
    int n_cp = ng_patch_net(s, t, cp);
    const double *x[3];
    ng_corners(s, t, x);
    ng_rec_scales(x, &r->coord, &r->size);
    r->deviation = ng_round_up(deviation(s, t, cp, n_cp));
    /* the flat closest point's barycentrics divide by the area: their
     * round-off moves the point along the triangle by about eps (coordinate
     * magnitude) size^2/(2 area), which a sliver turns large */
    double ab[3], ac[3], nn[3];
    ng_sub(x[1], x[0], ab);
    ng_sub(x[2], x[0], ac);
    ng_cross(ab, ac, nn);
    double area2 = ng_norm(nn);
    r->flat_error = ng_round_up(area2 > 0 ? 64*DBL_EPSILON*r->size*r->size/area2 : HUGE_VAL);
}

ng_status ng_bvh_build(ng_surface *s)
{
    size_t nt = s->n_tris;
    size_t cap = 2*nt + 1; /* a binary tree over nt leaves at most */
    /* nt <= NG_MAX_TRIANGLES, the leaf references' range: checked first by
     * ng_surface_build */
    ng_index *order = malloc(nt*sizeof *order);
    build_node *b = malloc(cap*sizeof *b);
    ng_index *inner_of = malloc(cap*sizeof *inner_of);
    s->tests = ng_query_alloc(nt*sizeof *s->tests);
    s->recs = ng_query_alloc(nt*sizeof *s->recs);
    s->slot = malloc(nt*sizeof *s->slot);
    if (!order || !b || !inner_of || !s->tests || !s->recs || !s->slot)
    {
        free(order);
        free(b);
        free(inner_of);
        return NG_ERR_NOMEM;
    }
    for (size_t t = 0; t < nt; ++t)
    {
        order[t] = (ng_index)t;
    }
    split_nodes(s, order, b, cap);
    ng_status st = compact(s, b, inner_of);
    if (st != NG_OK)
    {
        free(order);
        free(b);
        free(inner_of);
        return st;
    }
    double pad = local_pad(s);
    for (size_t j = 0; j < nt; ++j)
    {
        fill_test(s, order[j], pad, &s->tests[j]);
        fill_rec(s, order[j], &s->recs[j]);
        s->slot[order[j]] = (ng_index)j;
    }
    for (size_t i = 0; i < 3*s->n_points; ++i)
    {
        s->coord = fmax(s->coord, fabs(s->points[i]));
    }
    free(order);
    free(b);
    free(inner_of);
    free(s->boxes);
    free(s->flat_normal);
    free(s->size);
    s->boxes = s->flat_normal = s->size = NULL;
    return NG_OK;
}

/*
 * The paper's test and a lower bound on the distance from p (q in the
 * local frame) to the patch.  The test: the separating-axis theorem
 * between the control net's hull and the ball B(p, radius) on the test's
 * axes (the axis-aligned box of the patch is the leaf's): the ball
 * projects onto an axis a inside p.a -+ radius |a|.  The bound: the hull
 * lies, for each edge axis e, in the intersection of its slabs along the
 * normal n and along e, which are orthogonal, so the distance to the hull
 * is at least sqrt(s_n^2 + s_e^2), s_a the distance of p.a from the hull's
 * interval along a.  In single precision, the four axes at once where SSE is
 * there: the distances are within q->margin of the exact ones, and the
 * stored axes unit and orthogonal to single precision, so the radius is
 * widened by the margin and 1e-6 of itself, and the slab bound narrowed
 * by 1e-6; the bound is not lowered by the margin here: a caller compares
 * it with its distance widened by q->margin.  Returns the squared bound,
 * or -1 when the test separates the
 * patch from the ball.
 */
static double patch_bound2(const ng_patch_test *r, const ng_local_point *q, double radius)
{
    /* an integer axis u has |u| = NG_AXIS_SCALE (1 +- 3e-5), its components
     * rounded: a separation along it is divided by the largest |u| */
    const double unit = NG_AXIS_SCALE*(1 + 1e-4);
    double reach = ng_reach(q, radius);
    float reach_u = (float)(reach*unit*(1 + 0x1p-22)), sep[4]; /* >= reach |u| */
#if defined(__SSE2__)
    __m128 zero = _mm_setzero_ps();
    __m128i xy = _mm_loadu_si128((const __m128i *)r->axis[0]);
    __m128i zz = _mm_loadl_epi64((const __m128i *)r->axis[2]);
    __m128 ux = _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(xy, xy), 16));
    __m128 uy = _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpackhi_epi16(xy, xy), 16));
    __m128 uz = _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(zz, zz), 16));
    __m128 pc = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(q->f[0]), ux),
                                      _mm_mul_ps(_mm_set1_ps(q->f[1]), uy)),
                           _mm_mul_ps(_mm_set1_ps(q->f[2]), uz));
    __m128 s = _mm_max_ps(_mm_max_ps(_mm_sub_ps(_mm_loadu_ps(r->axis_lo), pc),
                                     _mm_sub_ps(pc, _mm_loadu_ps(r->axis_hi))), zero);
    if (_mm_movemask_ps(_mm_cmpgt_ps(s, _mm_set1_ps(reach_u))))
    {
        return -1;
    }
    _mm_storeu_ps(sep, s);
#else
    for (int a = 0; a < 4; ++a)
    {
        float pc = q->f[0]*(float)r->axis[0][a] + q->f[1]*(float)r->axis[1][a]
                 + q->f[2]*(float)r->axis[2][a];
        float below = r->axis_lo[a] - pc, above = pc - r->axis_hi[a];
        float d = below > above ? below : above;
        sep[a] = d > 0 ? d : 0;
        if (sep[a] > reach_u)
        {
            return -1;
        }
    }
#endif
    float e = sep[1] > sep[2] ? sep[1] : sep[2];
    e = sep[3] > e ? sep[3] : e;
    /* the integer axes are orthogonal to 1e-4 */
    return ((double)sep[0]*sep[0] + (double)e*e)*((1 - 2e-4)/(unit*unit));
}

double ng_patch_bound2(const ng_surface *s, size_t j, const ng_local_point *q,
                       double radius)
{
    return patch_bound2(&s->tests[j], q, radius);
}

/* The candidates of a leaf, nearest lower bound first: the records (offsets
 * from the leaf's first) whose test passes at radius and whose squared
 * bound is at most limit2, in idx[], their bounds in bound2[] (insertion
 * sort of at most 7); returns their count. */
int ng_leaf_candidates(const ng_surface *s, int32_t ref, const ng_local_point *q,
                       double radius, double limit2, int idx[8], double bound2[8])
{
    const ng_patch_test *r = s->tests + NG_LEAF_FIRST(ref);
    int n = 0;
    for (int j = 0; j < NG_LEAF_COUNT(ref); ++j)
    {
        double b2 = patch_bound2(&r[j], q, radius);
        if (!(b2 >= 0 && b2 <= limit2))
        {
            continue;
        }
        int k = n++;
        while (k > 0 && bound2[k - 1] > b2)
        {
            idx[k] = idx[k - 1];
            bound2[k] = bound2[k - 1];
            --k;
        }
        idx[k] = j;
        bound2[k] = b2;
    }
    return n;
}

static int compare_index(const void *a, const void *b)
{
    ng_index x = *(const ng_index *)a, y = *(const ng_index *)b;
    return (x > y) - (x < y);
}

void ng_each_leaf(const ng_surface *s, const ng_local_point *q,
                  void (*visit)(void *ctx, int32_t ref, float d2), void *ctx)
{
    if (s->root < 0)
    {
        visit(ctx, s->root, 0); /* a root leaf has no box: the search takes it */
        return;
    }
    for (size_t k = 0; k < s->n_nodes; ++k)
    {
        const ng_bvh_node *node = &s->nodes[k];
        float d2[NG_WIDTH];
        ng_node_dist2(node, q, d2);
        for (int c = 0; c < NG_WIDTH; ++c)
        {
            if (node->child[c] < 0 && NG_LEAF_COUNT(node->child[c]) > 0)
            {
                visit(ctx, node->child[c], d2[c]);
            }
        }
    }
}

/* A query of ng_query_patches: the point, the radius and its reach, and
 * the patches found so far. */
typedef struct query_state
{
    const ng_surface *s;
    const ng_local_point *q;
    double radius, reach2;
    ng_index *patches;
    size_t capacity, count;
} query_state;

/* The patches of leaf ref that pass the test. */
static void query_leaf(query_state *qs, int32_t ref)
{
    size_t first = (size_t)NG_LEAF_FIRST(ref);
    for (size_t j = first; j < first + (size_t)NG_LEAF_COUNT(ref); ++j)
    {
        if (patch_bound2(&qs->s->tests[j], qs->q, qs->radius) >= 0)
        {
            if (qs->count < qs->capacity) qs->patches[qs->count] = qs->s->tests[j].tri;
            ++qs->count;
        }
    }
}

/* By brute force (ng_each_leaf): the leaves whose box is within reach. */
static void query_leaf_within(void *ctx, int32_t ref, float d2)
{
    query_state *qs = ctx;
    if (d2 <= qs->reach2)
    {
        query_leaf(qs, ref);
    }
}

/* Through the hierarchy: the children within reach of every node reached. */
static void query_bvh(query_state *qs)
{
    int32_t stack[NG_QUERY_STACK];
    size_t depth = 0;
    stack[depth++] = qs->s->root; /* its box is tested by its node */
    while (depth)
    {
        int32_t ref = stack[--depth];
        if (ref < 0)
        {
            query_leaf(qs, ref);
            continue;
        }
        const ng_bvh_node *node = &qs->s->nodes[ref];
        float d2[NG_WIDTH];
        ng_node_dist2(node, qs->q, d2);
        for (int c = 0; c < NG_WIDTH; ++c)
        {
            if (d2[c] <= qs->reach2)
            {
                stack[depth++] = node->child[c];
            }
        }
    }
}

size_t ng_query_patches(const ng_surface *s, const double p[3], double radius,
                        ng_search_method method, ng_index *patches,
                        size_t capacity)
{
    double pl[3];
    ng_to_local(s, p, pl);
    ng_local_point lp = ng_local_point_of(s, pl);
    double reach = ng_reach(&lp, radius);
    query_state qs = {s, &lp, radius, reach*reach, patches, capacity, 0};
    if (method == NG_SEARCH_BRUTE_FORCE)
    {
        ng_each_leaf(s, &lp, query_leaf_within, &qs);
    }
    else
    {
        query_bvh(&qs);
    }
    size_t n = qs.count < capacity ? qs.count : capacity;
    if (n > 1)
    {
        qsort(patches, n, sizeof *patches, compare_index);
    }
    return qs.count;
}
