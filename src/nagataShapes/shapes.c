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
