/*
 * bvh.c - bounding-volume hierarchy over the patches' control-net boxes, and
 * the candidate test shared with the brute-force reference.
 *
 * Build: top-down, split at the median of the box centres along the longest
 * axis of their extent (quickselect, so O(n log n) overall), leaves of at
 * most NG_LEAF_SIZE patches.  Children of a node are stored next to each
 * other.  The hierarchy stores no radius: a query pads by its own radius.
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"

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

static void node_bounds(const ng_surface *s, ng_bvh_node *node)
{
    for (int i = 0; i < 3; ++i)
    {
        node->lo[i] = HUGE_VAL;
        node->hi[i] = -HUGE_VAL;
    }
    for (ng_index j = node->first; j < node->first + node->count; ++j)
    {
        const double *b = s->boxes + 6*s->order[j];
        for (int i = 0; i < 3; ++i)
        {
            node->lo[i] = fmin(node->lo[i], b[i]);
            node->hi[i] = fmax(node->hi[i], b[3 + i]);
        }
    }
}

ng_status ng_bvh_build(ng_surface *s)
{
    size_t nt = s->n_tris;
    size_t cap = 2*nt + 1; /* a binary tree over nt leaves at most */
    s->order = malloc(nt*sizeof *s->order);
    s->nodes = malloc(cap*sizeof *s->nodes);
    if (!s->order || !s->nodes)
    {
        return NG_ERR_NOMEM;
    }
    for (size_t t = 0; t < nt; ++t)
    {
        s->order[t] = (ng_index)t;
    }

    /* nodes to split: an explicit stack of indices */
    size_t stack[NG_STACK_DEPTH], depth = 0, n_nodes = 1;
    s->nodes[0].first = 0;
    s->nodes[0].count = (ng_index)nt;
    node_bounds(s, &s->nodes[0]);
    stack[depth++] = 0;
    while (depth)
    {
        ng_bvh_node *node = &s->nodes[stack[--depth]];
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
                double c = centre(s, s->order[j], i);
                clo[i] = fmin(clo[i], c);
                chi[i] = fmax(chi[i], c);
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
        size_t n = (size_t)node->count, half = n/2;
        quickselect(s, s->order + node->first, n, half, axis);

        if (n_nodes + 2 > cap || depth + 2 > NG_STACK_DEPTH)
        {
            continue; /* cannot happen: stay a leaf */
        }
        ng_bvh_node *left = &s->nodes[n_nodes], *right = &s->nodes[n_nodes + 1];
        left->first = node->first;
        left->count = (ng_index)half;
        right->first = node->first + (ng_index)half;
        right->count = node->count - (ng_index)half;
        node_bounds(s, left);
        node_bounds(s, right);
        node->first = (ng_index)n_nodes;
        node->count = 0;
        stack[depth++] = n_nodes;
        stack[depth++] = n_nodes + 1;
        n_nodes += 2;
    }
    s->n_nodes = n_nodes;
    ng_bvh_node *fit = realloc(s->nodes, n_nodes*sizeof *s->nodes);
    if (fit)
    {
        s->nodes = fit;
    }
    return NG_OK;
}

/*
 * The paper's test: the axis-aligned box of the patch (its control net) within
 * radius of p, then the separating-axis theorem between the control net's
 * convex hull, which contains the patch, and the ball B(p, radius): the flat
 * triangle's normal and its three in-plane edge normals are tried as axes
 * (the coordinate axes are the box test).  The hull projects onto an axis a
 * inside [min cp.a, max cp.a] and the ball inside p.a -+ radius.
 */
int ng_patch_may_touch(const ng_surface *s, ng_index t, const double p[3],
                       double radius)
{
    if (ng_box_dist2(s->boxes + 6*t, s->boxes + 6*t + 3, p) > radius*radius)
    {
        return 0;
    }
    double cp[10][3];
    int n_cp = ng_patch_net(s, t, cp);
    double axes[4][3];
    const double *n = s->flat_normal + 3*t;
    memcpy(axes[0], n, sizeof axes[0]);
    for (int k = 0; k < 3; ++k)
    {
        double e[3];
        ng_sub(cp[(k + 1)%3], cp[k], e);
        ng_cross(e, n, axes[1 + k]);
        ng_normalise(axes[1 + k]);
    }
    for (int a = 0; a < 4; ++a)
    {
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (int k = 0; k < n_cp; ++k)
        {
            double x = ng_dot(cp[k], axes[a]);
            lo = fmin(lo, x);
            hi = fmax(hi, x);
        }
        double pc = ng_dot(p, axes[a]);
        if (pc + radius < lo || pc - radius > hi)
        {
            return 0;
        }
    }
    return 1;
}

static int compare_index(const void *a, const void *b)
{
    ng_index x = *(const ng_index *)a, y = *(const ng_index *)b;
    return (x > y) - (x < y);
}

size_t ng_query_patches(const ng_surface *s, const double p[3], double radius,
                        ng_search_method method, ng_index *patches,
                        size_t capacity)
{
    size_t count = 0;
    if (method == NG_SEARCH_BRUTE_FORCE)
    {
        for (size_t t = 0; t < s->n_tris; ++t)
        {
            if (ng_patch_may_touch(s, (ng_index)t, p, radius))
            {
                if (count < capacity) patches[count] = (ng_index)t;
                ++count;
            }
        }
        return count;
    }

    size_t stack[NG_STACK_DEPTH], depth = 0;
    stack[depth++] = 0;
    while (depth)
    {
        const ng_bvh_node *node = &s->nodes[stack[--depth]];
        if (ng_box_dist2(node->lo, node->hi, p) > radius*radius)
        {
            continue;
        }
        if (node->count == 0)
        {
            stack[depth++] = (size_t)node->first;
            stack[depth++] = (size_t)node->first + 1;
            continue;
        }
        for (ng_index j = node->first; j < node->first + node->count; ++j)
        {
            ng_index t = s->order[j];
            if (ng_patch_may_touch(s, t, p, radius))
            {
                if (count < capacity) patches[count] = t;
                ++count;
            }
        }
    }
    size_t n = count < capacity ? count : capacity;
    if (n > 1)
    {
        qsort(patches, n, sizeof *patches, compare_index);
    }
    return count;
}
