/*
 * shapes.c - analytical surfaces for tests, benchmarks and tutorials (see
 * nagata/shapes.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nagata/shapes.h"

#define PI 3.14159265358979323846

void ng_shape_free(ng_shape *m)
{
    free(m->points);
    free(m->triangles);
    free(m->normals);
    memset(m, 0, sizeof *m);
}

/* The shapes are for tests and tools: running out of memory ends them. */
static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p)
    {
        abort();
    }
    return p;
}

/* ---- sphere: icosahedron refinement, midpoints shared through an edge map ---- */

typedef struct edge_map
{
    size_t cap;
    long long *key;
    ng_index *value;
} edge_map;

static ng_index midpoint(edge_map *map, ng_shape *m, size_t *np, ng_index a,
                         ng_index b, double radius)
{
    long long lo = a < b ? a : b, hi = a < b ? b : a;
    long long key = lo*4000000LL + hi;
    size_t slot = (size_t)(key*2654435761ULL) % map->cap;
    while (map->key[slot] >= 0)
    {
        if (map->key[slot] == key)
        {
            return map->value[slot];
        }
        slot = (slot + 1) % map->cap;
    }
    double *p = m->points + 3*(*np);
    double len = 0;
    for (int i = 0; i < 3; ++i)
    {
        p[i] = 0.5*(m->points[3*a + i] + m->points[3*b + i]);
        len += p[i]*p[i];
    }
    len = sqrt(len);
    for (int i = 0; i < 3; ++i)
    {
        p[i] *= radius/len;
    }
    map->key[slot] = key;
    map->value[slot] = (ng_index)(*np);
    return (ng_index)(*np)++;
}

ng_shape ng_shape_sphere(int level, double radius)
{
    const double g = (1 + sqrt(5.0))/2;
    const double ico_p[12][3] = {
        {-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
        {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
        {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    const ng_index ico_t[20][3] = {
        {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
        {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
        {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
        {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};

    size_t nt = 20, np = 12;
    for (int l = 0; l < level; ++l)
    {
        np += 3*nt/2;
        nt *= 4;
    }
    ng_shape m;
    m.points = xmalloc(3*np*sizeof(double));
    m.triangles = xmalloc(3*nt*sizeof(ng_index));
    m.normals = xmalloc(3*np*sizeof(double));
    size_t cur_np = 12, cur_nt = 20;
    for (int i = 0; i < 12; ++i)
    {
        double len = sqrt(ico_p[i][0]*ico_p[i][0] + ico_p[i][1]*ico_p[i][1]
                          + ico_p[i][2]*ico_p[i][2]);
        for (int k = 0; k < 3; ++k)
        {
            m.points[3*i + k] = ico_p[i][k]*radius/len;
        }
    }
    memcpy(m.triangles, ico_t, sizeof ico_t);

    ng_index *next = xmalloc(3*nt*sizeof(ng_index));
    for (int l = 0; l < level; ++l)
    {
        edge_map map;
        map.cap = 4*cur_nt + 7;
        map.key = xmalloc(map.cap*sizeof *map.key);
        map.value = xmalloc(map.cap*sizeof *map.value);
        for (size_t i = 0; i < map.cap; ++i)
        {
            map.key[i] = -1;
        }
        for (size_t t = 0; t < cur_nt; ++t)
        {
            ng_index a = m.triangles[3*t], b = m.triangles[3*t + 1],
                     c = m.triangles[3*t + 2];
            ng_index ab = midpoint(&map, &m, &cur_np, a, b, radius);
            ng_index bc = midpoint(&map, &m, &cur_np, b, c, radius);
            ng_index ca = midpoint(&map, &m, &cur_np, c, a, radius);
            ng_index quad[4][3] = {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}};
            memcpy(next + 12*t, quad, sizeof quad);
        }
        cur_nt *= 4;
        memcpy(m.triangles, next, 3*cur_nt*sizeof(ng_index));
        free(map.key);
        free(map.value);
    }
    free(next);
    m.n_points = cur_np;
    m.n_triangles = cur_nt;
    for (size_t i = 0; i < cur_np; ++i)
    {
        for (int k = 0; k < 3; ++k)
        {
            m.normals[3*i + k] = m.points[3*i + k]/radius;
        }
    }
    return m;
}

ng_shape ng_shape_cylinder(int n_theta, int n_z, double radius, double theta0,
                             double span, double dz, int inward)
{
    int closed = fabs(span - 2*PI) < 1e-12;
    int n_cols = closed ? n_theta : n_theta + 1;
    ng_shape m;
    m.n_points = (size_t)n_cols*(n_z + 1);
    m.n_triangles = 2*(size_t)n_theta*n_z;
    m.points = xmalloc(3*m.n_points*sizeof(double));
    m.normals = xmalloc(3*m.n_points*sizeof(double));
    m.triangles = xmalloc(3*m.n_triangles*sizeof(ng_index));
    for (int j = 0; j <= n_z; ++j)
    {
        for (int i = 0; i < n_cols; ++i)
        {
            double th = theta0 + span*i/n_theta;
            size_t p = (size_t)j*n_cols + i;
            m.points[3*p] = radius*cos(th);
            m.points[3*p + 1] = radius*sin(th);
            m.points[3*p + 2] = dz*j;
            double s = inward ? -1 : 1;
            m.normals[3*p] = s*cos(th);
            m.normals[3*p + 1] = s*sin(th);
            m.normals[3*p + 2] = 0;
        }
    }
    size_t t = 0;
    for (int j = 0; j < n_z; ++j)
    {
        for (int i = 0; i < n_theta; ++i)
        {
            ng_index a = (ng_index)(j*n_cols + i);
            ng_index b = (ng_index)(j*n_cols + (i + 1)%n_cols);
            ng_index c = (ng_index)((j + 1)*n_cols + (i + 1)%n_cols);
            ng_index d = (ng_index)((j + 1)*n_cols + i);
            /* outward: (b - a) x (d - a) = theta-direction x z = radial */
            ng_index t1[3] = {a, b, c}, t2[3] = {a, c, d};
            if (inward)
            {
                ng_index tmp = t1[1]; t1[1] = t1[2]; t1[2] = tmp;
                tmp = t2[1]; t2[1] = t2[2]; t2[2] = tmp;
            }
            memcpy(m.triangles + 3*t++, t1, sizeof t1);
            memcpy(m.triangles + 3*t++, t2, sizeof t2);
        }
    }
    return m;
}

ng_shape ng_shape_box(int n, double a, double b, double c)
{
    /* six faces, points duplicated per face and then merged by position */
    size_t per_face = (size_t)(n + 1)*(n + 1);
    size_t np_raw = 6*per_face, nt = 12*(size_t)n*n;
    double *raw = xmalloc(3*np_raw*sizeof(double));
    ng_shape m;
    m.triangles = xmalloc(3*nt*sizeof(ng_index));
    m.normals = NULL;
    const double ext[3] = {a, b, c};
    size_t t = 0;
    for (int f = 0; f < 6; ++f)
    {
        int axis = f/2, hi = f%2;
        int u = (axis + 1)%3, v = (axis + 2)%3;
        for (int j = 0; j <= n; ++j)
        {
            for (int i = 0; i <= n; ++i)
            {
                double *p = raw + 3*(f*per_face + (size_t)j*(n + 1) + i);
                p[axis] = hi ? ext[axis] : 0;
                p[u] = ext[u]*i/n;
                p[v] = ext[v]*j/n;
            }
        }
        for (int j = 0; j < n; ++j)
        {
            for (int i = 0; i < n; ++i)
            {
                ng_index p00 = (ng_index)(f*per_face + (size_t)j*(n + 1) + i);
                ng_index p10 = p00 + 1, p01 = p00 + (n + 1), p11 = p01 + 1;
                /* (u x v) = +axis: counter-clockwise in (u, v) faces +axis */
                ng_index t1[3] = {p00, p10, p11}, t2[3] = {p00, p11, p01};
                if (!hi)
                {
                    ng_index tmp = t1[1]; t1[1] = t1[2]; t1[2] = tmp;
                    tmp = t2[1]; t2[1] = t2[2]; t2[2] = tmp;
                }
                memcpy(m.triangles + 3*t++, t1, sizeof t1);
                memcpy(m.triangles + 3*t++, t2, sizeof t2);
            }
        }
    }
    /* merge coincident points (exact coordinates by construction) */
    ng_index *map = xmalloc(np_raw*sizeof(ng_index));
    m.points = xmalloc(3*np_raw*sizeof(double));
    size_t np = 0;
    for (size_t i = 0; i < np_raw; ++i)
    {
        size_t k = 0;
        for (; k < np; ++k)
        {
            if (memcmp(m.points + 3*k, raw + 3*i, 3*sizeof(double)) == 0)
            {
                break;
            }
        }
        if (k == np)
        {
            memcpy(m.points + 3*np++, raw + 3*i, 3*sizeof(double));
        }
        map[i] = (ng_index)k;
    }
    for (size_t i = 0; i < 3*nt; ++i)
    {
        m.triangles[i] = map[m.triangles[i]];
    }
    free(map);
    free(raw);
    m.n_points = np;
    m.n_triangles = nt;
    return m;
}

ng_surface_input ng_shape_input(const ng_shape *m)
{
    ng_surface_input in;
    in.n_points = m->n_points;
    in.points = m->points;
    in.n_triangles = m->n_triangles;
    in.triangles = m->triangles;
    in.point_normals = m->normals;
    return in;
}

double ng_shape_random(unsigned long long *state, double a, double b)
{
    /* splitmix64 */
    unsigned long long z = (*state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27))*0x94D049BB133111EBULL;
    z ^= z >> 31;
    return a + (b - a)*((z >> 11)*(1.0/9007199254740992.0));
}

/*
 * Irregular versions.  Every point moves along the exact surface by up to
 * `jitter` times the local spacing in each parameter direction (uniform, from
 * `seed`); points on an open boundary move along it only.  The points move
 * one after the other, and a move that would leave one of the point's
 * triangles with less than a quarter of its regular area (or folded) is
 * drawn again (up to 20 times, else the point stays): two neighbours moving
 * towards each other by 0.3 each can fold a right triangle.
 */

/* Grid of (n_i x n_j) points with offsets (du, dv) in cell units, quads
 * split as ng_shape_cylinder does ((a, b, c), (a, c, d)); periodic in i when
 * wrap_i, in j when wrap_j.  Signed area of triangle (p, q, r) in cell units. */
typedef struct grid_jitter
{
    int n_i, n_j, wrap_i, wrap_j;
    double *du, *dv;
} grid_jitter;

static double grid_area(const grid_jitter *g, int i0, int j0, const int di[3],
                        const int dj[3])
{
    double x[3], y[3];
    for (int k = 0; k < 3; ++k)
    {
        int i = i0 + di[k], j = j0 + dj[k];
        int ii = g->wrap_i ? (i + g->n_i)%g->n_i : i;
        int jj = g->wrap_j ? (j + g->n_j)%g->n_j : j;
        x[k] = i + g->du[(size_t)jj*g->n_i + ii];
        y[k] = j + g->dv[(size_t)jj*g->n_i + ii];
    }
    return 0.5*((x[1] - x[0])*(y[2] - y[0]) - (x[2] - x[0])*(y[1] - y[0]));
}

/* Whether the triangles of the quads around grid point (i, j) keep a
 * quarter of their regular area 1/2. */
static int grid_point_ok(const grid_jitter *g, int i, int j)
{
    static const int ai[3] = {0, 1, 1}, aj[3] = {0, 0, 1};
    static const int bi[3] = {0, 1, 0}, bj[3] = {0, 1, 1};
    for (int qi = i - 1; qi <= i; ++qi)
    {
        for (int qj = j - 1; qj <= j; ++qj)
        {
            int in_i = g->wrap_i || (qi >= 0 && qi < g->n_i - 1);
            int in_j = g->wrap_j || (qj >= 0 && qj < g->n_j - 1);
            if (in_i && in_j && (grid_area(g, qi, qj, ai, aj) < 0.125
                              || grid_area(g, qi, qj, bi, bj) < 0.125))
            {
                return 0;
            }
        }
    }
    return 1;
}

static void grid_jitter_points(grid_jitter *g, double jitter, int fix_ends_i,
                               int fix_ends_j, unsigned long long *seed)
{
    for (int j = 0; j < g->n_j; ++j)
    {
        for (int i = 0; i < g->n_i; ++i)
        {
            size_t p = (size_t)j*g->n_i + i;
            int free_i = !(fix_ends_i && (i == 0 || i == g->n_i - 1));
            int free_j = !(fix_ends_j && (j == 0 || j == g->n_j - 1));
            for (int attempt = 0; attempt < 20; ++attempt)
            {
                g->du[p] = free_i ? jitter*ng_shape_random(seed, -1, 1) : 0;
                g->dv[p] = free_j ? jitter*ng_shape_random(seed, -1, 1) : 0;
                if (grid_point_ok(g, i, j))
                {
                    break;
                }
                g->du[p] = g->dv[p] = 0;
            }
        }
    }
}

static grid_jitter grid_new(int n_i, int n_j, int wrap_i, int wrap_j)
{
    grid_jitter g = {n_i, n_j, wrap_i, wrap_j, NULL, NULL};
    g.du = xmalloc((size_t)n_i*n_j*sizeof *g.du);
    g.dv = xmalloc((size_t)n_i*n_j*sizeof *g.dv);
    for (size_t p = 0; p < (size_t)n_i*n_j; ++p)
    {
        g.du[p] = g.dv[p] = 0;
    }
    return g;
}

/* Area of triangle t of m projected on its outward radial direction
 * (negative when folded). */
static double tri_area_along(const ng_shape *m, size_t t, double radius)
{
    const double *a = m->points + 3*m->triangles[3*t];
    const double *b = m->points + 3*m->triangles[3*t + 1];
    const double *c = m->points + 3*m->triangles[3*t + 2];
    double ab[3], ac[3], x[3], mid[3];
    for (int k = 0; k < 3; ++k)
    {
        ab[k] = b[k] - a[k];
        ac[k] = c[k] - a[k];
        mid[k] = (a[k] + b[k] + c[k])/(3*radius);
    }
    x[0] = ab[1]*ac[2] - ab[2]*ac[1];
    x[1] = ab[2]*ac[0] - ab[0]*ac[2];
    x[2] = ab[0]*ac[1] - ab[1]*ac[0];
    return 0.5*(x[0]*mid[0] + x[1]*mid[1] + x[2]*mid[2]);
}

void ng_shape_jitter_sphere(ng_shape *m, double radius, double jitter,
                            unsigned long long seed)
{
    /* spacing: the shortest edge at each point; incidence for the check */
    size_t np = m->n_points, nt = m->n_triangles;
    double *h = xmalloc(np*sizeof *h);
    size_t *start = xmalloc((np + 1)*sizeof *start), *tri_of = xmalloc(3*nt*sizeof *tri_of);
    double *area0 = xmalloc(nt*sizeof *area0);
    for (size_t i = 0; i <= np; ++i) start[i] = 0;
    for (size_t i = 0; i < np; ++i) h[i] = HUGE_VAL;
    for (size_t t = 0; t < nt; ++t)
    {
        area0[t] = tri_area_along(m, t, radius);
        for (int k = 0; k < 3; ++k)
        {
            ng_index a = m->triangles[3*t + k], b = m->triangles[3*t + (k + 1)%3];
            double d = 0;
            for (int c = 0; c < 3; ++c)
            {
                double e = m->points[3*a + c] - m->points[3*b + c];
                d += e*e;
            }
            d = sqrt(d);
            h[a] = fmin(h[a], d);
            h[b] = fmin(h[b], d);
            start[a + 1]++;
        }
    }
    for (size_t i = 0; i < np; ++i) start[i + 1] += start[i];
    {
        size_t *fill = xmalloc(np*sizeof *fill);
        memcpy(fill, start, np*sizeof *fill);
        for (size_t t = 0; t < nt; ++t)
            for (int k = 0; k < 3; ++k)
                tri_of[fill[m->triangles[3*t + k]]++] = t;
        free(fill);
    }
    for (size_t i = 0; i < np; ++i)
    {
        double *x = m->points + 3*i, old[3] = {x[0], x[1], x[2]};
        double e1[3], e2[3], n[3] = {x[0]/radius, x[1]/radius, x[2]/radius};
        double a[3] = {fabs(n[0]) > 0.6 ? 0 : 1, fabs(n[0]) > 0.6 ? 1 : 0, 0};
        e1[0] = n[1]*a[2] - n[2]*a[1];
        e1[1] = n[2]*a[0] - n[0]*a[2];
        e1[2] = n[0]*a[1] - n[1]*a[0];
        double l = sqrt(e1[0]*e1[0] + e1[1]*e1[1] + e1[2]*e1[2]);
        for (int c = 0; c < 3; ++c) e1[c] /= l;
        e2[0] = n[1]*e1[2] - n[2]*e1[1];
        e2[1] = n[2]*e1[0] - n[0]*e1[2];
        e2[2] = n[0]*e1[1] - n[1]*e1[0];
        for (int attempt = 0; attempt < 20; ++attempt)
        {
            double du = jitter*h[i]*ng_shape_random(&seed, -1, 1);
            double dv = jitter*h[i]*ng_shape_random(&seed, -1, 1);
            double r = 0;
            for (int c = 0; c < 3; ++c)
            {
                x[c] = old[c] + du*e1[c] + dv*e2[c];
                r += x[c]*x[c];
            }
            r = sqrt(r);
            for (int c = 0; c < 3; ++c) x[c] *= radius/r;
            int ok = 1;
            for (size_t k = start[i]; k < start[i + 1] && ok; ++k)
            {
                ok = tri_area_along(m, tri_of[k], radius) >= 0.25*area0[tri_of[k]];
            }
            if (ok)
            {
                break;
            }
            memcpy(x, old, sizeof old);
        }
        for (int c = 0; c < 3; ++c) m->normals[3*i + c] = x[c]/radius;
    }
    free(h);
    free(start);
    free(tri_of);
    free(area0);
}

ng_shape ng_shape_cylinder_jittered(int n_theta, int n_z, double radius,
                                    double theta0, double span, double dz,
                                    int inward, double jitter,
                                    unsigned long long seed)
{
    ng_shape m = ng_shape_cylinder(n_theta, n_z, radius, theta0, span, dz, inward);
    int closed = fabs(span - 2*PI) < 1e-12;
    int n_cols = closed ? n_theta : n_theta + 1;
    grid_jitter g = grid_new(n_cols, n_z + 1, closed, 0);
    grid_jitter_points(&g, jitter, !closed, 1, &seed);
    for (int j = 0; j <= n_z; ++j)
    {
        for (int i = 0; i < n_cols; ++i)
        {
            size_t p = (size_t)j*n_cols + i;
            double th = theta0 + span*(i + g.du[p])/n_theta, z = dz*(j + g.dv[p]);
            double s = inward ? -1 : 1;
            m.points[3*p] = radius*cos(th);
            m.points[3*p + 1] = radius*sin(th);
            m.points[3*p + 2] = z;
            m.normals[3*p] = s*cos(th);
            m.normals[3*p + 1] = s*sin(th);
            m.normals[3*p + 2] = 0;
        }
    }
    free(g.du);
    free(g.dv);
    return m;
}

ng_shape ng_shape_torus(int n_u, int n_v, double big_r, double small_r,
                        double jitter, unsigned long long seed)
{
    ng_shape m;
    m.n_points = (size_t)n_u*n_v;
    m.n_triangles = 2*(size_t)n_u*n_v;
    m.points = xmalloc(3*m.n_points*sizeof(double));
    m.normals = xmalloc(3*m.n_points*sizeof(double));
    m.triangles = xmalloc(3*m.n_triangles*sizeof(ng_index));
    grid_jitter g = grid_new(n_u, n_v, 1, 1);
    grid_jitter_points(&g, jitter, 0, 0, &seed);
    for (int j = 0; j < n_v; ++j)
    {
        for (int i = 0; i < n_u; ++i)
        {
            size_t p = (size_t)j*n_u + i;
            double u = 2*PI*(i + g.du[p])/n_u, v = 2*PI*(j + g.dv[p])/n_v;
            double n[3] = {cos(v)*cos(u), cos(v)*sin(u), sin(v)};
            for (int c = 0; c < 3; ++c)
            {
                double axis = c < 2 ? big_r*(c == 0 ? cos(u) : sin(u)) : 0;
                m.points[3*p + c] = axis + small_r*n[c];
                m.normals[3*p + c] = n[c];
            }
        }
    }
    free(g.du);
    free(g.dv);
    size_t t = 0;
    for (int j = 0; j < n_v; ++j)
    {
        for (int i = 0; i < n_u; ++i)
        {
            ng_index a = (ng_index)(j*n_u + i);
            ng_index b = (ng_index)(j*n_u + (i + 1)%n_u);
            ng_index c = (ng_index)(((j + 1)%n_v)*n_u + (i + 1)%n_u);
            ng_index d = (ng_index)(((j + 1)%n_v)*n_u + i);
            /* outward: d/du x d/dv points along n */
            ng_index t1[3] = {a, b, c}, t2[3] = {a, c, d};
            memcpy(m.triangles + 3*t++, t1, sizeof t1);
            memcpy(m.triangles + 3*t++, t2, sizeof t2);
        }
    }
    return m;
}
