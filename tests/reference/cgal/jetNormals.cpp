// nagataContact: CGAL's jet fitting (Monge_via_jet_fitting, Cazals and
// Pouget) as an independent reference for the core's jet vertex normals.
//
//     jetNormals        (built and run by tests/reference/cgal/jetNormals.sh)
//
// On irregular cylinders (15, 7.5, 3.75 degree facets) and icospheres
// (levels 2 to 5), points moved along the exact surface by up to 0.3 of the
// spacing, seeds 1 to 3 (libnagataShapes): the largest angle between the
// exact normal and (a) the core's pointNormals jet, (b) CGAL's degree-4 jet
// (d_monge 2) over the same point's two rings of neighbours (CGAL's own
// example uses rings), interior points only.  Prints one line per mesh:
//     shape seed facet_deg core_deg cgal_deg
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Monge_via_jet_fitting.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

extern "C" {
#include "nagata/nagata.h"
#include "nagata/shapes.h"
}

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Monge_via_jet_fitting<Kernel> Fitting;

static double angleDeg(const double a[3], const double b[3])
{
    const double c[3] = {a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2], a[0]*b[1] - a[1]*b[0]};
    const double dot = std::fabs(a[0]*b[0] + a[1]*b[1] + a[2]*b[2]);
    return std::atan2(std::sqrt(c[0]*c[0] + c[1]*c[1] + c[2]*c[2]), dot)*180/M_PI;
}

static void compare(const char* shape, unsigned long long seed, double facet, ng_shape& m)
{
    // the core
    ng_surface_config cfg = ng_surface_config_default();
    ng_surface_input in = ng_shape_input(&m);
    ng_surface* s = nullptr;
    ng_surface_info info;
    if (ng_surface_build(&in, &cfg, &s, &info) != NG_OK)
    {
        std::printf("%s build failed\n", shape);
        return;
    }
    const size_t np = m.n_points, nt = m.n_triangles;
    std::vector<std::set<ng_index>> adjacent(np);
    std::vector<char> boundary(np, 0);
    std::vector<double> normal(3*np, 0);
    for (size_t t = 0; t < nt; ++t)
    {
        ng_index v[3];
        ng_surface_triangle(s, ng_index(t), v);
        for (int k = 0; k < 3; ++k)
        {
            adjacent[v[k]].insert(v[(k + 1)%3]);
            adjacent[v[k]].insert(v[(k + 2)%3]);
            if (ng_surface_neighbour(s, ng_index(t), k, nullptr) < 0)
            {
                boundary[v[k]] = boundary[v[(k + 1)%3]] = 1;
            }
            ng_surface_corner_normal(s, ng_index(t), k, &normal[3*v[k]]);
        }
    }
    double coreWorst = 0, cgalWorst = 0;
    for (size_t p = 0; p < np; ++p)
    {
        if (boundary[p])
        {
            continue;
        }
        // the point and its two rings
        std::set<ng_index> ring(adjacent[p].begin(), adjacent[p].end());
        for (ng_index q : adjacent[p])
        {
            ring.insert(adjacent[q].begin(), adjacent[q].end());
        }
        ring.erase(ng_index(p));
        std::vector<Kernel::Point_3> pts;
        pts.emplace_back(m.points[3*p], m.points[3*p + 1], m.points[3*p + 2]);
        for (ng_index q : ring)
        {
            pts.emplace_back(m.points[3*q], m.points[3*q + 1], m.points[3*q + 2]);
        }
        Fitting fitting;
        const Fitting::Monge_form form = fitting(pts.begin(), pts.end(), 4, 2);
        const Kernel::Vector_3 n = form.normal_direction();
        const double cgal[3] = {n.x(), n.y(), n.z()};
        coreWorst = std::max(coreWorst, angleDeg(&normal[3*p], &m.normals[3*p]));
        cgalWorst = std::max(cgalWorst, angleDeg(cgal, &m.normals[3*p]));
    }
    std::printf("%s %llu %.2f %.4e %.4e\n", shape, seed, facet, coreWorst, cgalWorst);
    ng_surface_destroy(s);
}

int main()
{
    std::printf("shape seed facet_deg core_deg cgal_deg\n");
    for (unsigned long long seed = 1; seed <= 3; ++seed)
    {
        for (int n : {24, 48, 96})
        {
            ng_shape m = ng_shape_cylinder_jittered(n, 8, 1.0, 0, 2*M_PI, 2*M_PI/n, 0, 0.3, seed);
            compare("cylinder", seed, 360.0/n, m);
            ng_shape_free(&m);
        }
        for (int level = 2; level <= 5; ++level)
        {
            ng_shape m = ng_shape_sphere(level, 1.0);
            ng_shape_jitter_sphere(&m, 1.0, 0.3, seed);
            compare("icosphere", seed, 63.4/(1 << level), m);
            ng_shape_free(&m);
        }
    }
    return 0;
}
