/*
 * references.C - CGAL's and Embree's closest point on a triangle mesh, for
 * nagataBench (interface and conventions: references.h).
 *
 * CGAL: AABB_tree of Triangle_3 (Simple_cartesian<double>), built by its
 * constructor, then accelerate_distance_queries() (the KD-tree that gives
 * each query its starting hint); closest_point_and_primitive per query.
 *
 * Embree: one triangle geometry (single-precision vertices) in a scene
 * committed on the process's device of one thread (created by the first
 * build); rtcPointQuery per query with a
 * callback that computes the closest point on the triangle in double from
 * the double vertices (Ericson, Real-Time Collision Detection 5.1.5: the
 * Voronoi region of the point among the triangle's vertices, edges and
 * face), keeps the nearest, and shrinks the query radius to it.  The
 * hierarchy's boxes and the query point are single precision, so the radius
 * is rounded up by a few single-precision units of the coordinates: a
 * triangle nearer than the best found is never culled, and the distances
 * compare with CGAL's and ours to double precision.
 */
#include "references.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <embree3/rtcore.h>

#include "nagata/nagata.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Triangle_3 Triangle;
typedef std::vector<Triangle>::const_iterator TriangleIterator;
typedef CGAL::AABB_triangle_primitive<Kernel, TriangleIterator> Primitive;
typedef CGAL::AABB_traits<Kernel, Primitive> Traits;
typedef CGAL::AABB_tree<Traits> Tree;

} // namespace

// The C interface's opaque handle: one engine behind a virtual query.
struct bench_reference
{
    virtual ~bench_reference() {}
    virtual long distances(const double *queries, long n, double radius, int warm,
                           double *out) const = 0;
};

namespace
{

class CgalReference : public bench_reference
{
public:
    CgalReference(const double *x, const int32_t *tri, size_t nt)
    {
        triangles_.reserve(nt);
        for (size_t t = 0; t < nt; ++t)
        {
            const double *a = x + 3*tri[3*t], *b = x + 3*tri[3*t + 1], *c = x + 3*tri[3*t + 2];
            triangles_.push_back(Triangle(Point(a[0], a[1], a[2]), Point(b[0], b[1], b[2]),
                                          Point(c[0], c[1], c[2])));
        }
        tree_.reset(new Tree(triangles_.begin(), triangles_.end()));
        tree_->accelerate_distance_queries();
    }

    long distances(const double *q, long n, double, int warm, double *out) const override
    {
        Tree::Point_and_primitive_id hit;
        for (long i = 0; i < n; ++i)
        {
            const Point p(q[3*i], q[3*i + 1], q[3*i + 2]);
            hit = warm && i > 0 ? tree_->closest_point_and_primitive(p, hit)
                                : tree_->closest_point_and_primitive(p);
            out[i] = std::sqrt(CGAL::squared_distance(p, hit.first));
        }
        return 0;
    }

private:
    std::vector<Triangle> triangles_;
    std::unique_ptr<Tree> tree_;
};

inline double dot(const double a[3], const double b[3])
{
    return a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
}

inline void sub(const double a[3], const double b[3], double out[3])
{
    out[0] = a[0] - b[0];
    out[1] = a[1] - b[1];
    out[2] = a[2] - b[2];
}

// Squared distance of p to the triangle abc: the closest point is a + v ab
// + w ac with (v, w) from the region p falls in (Ericson 5.1.5).
double triangleDist2(const double p[3], const double a[3], const double b[3],
                     const double c[3])
{
    double ab[3], ac[3], ap[3], x[3];
    sub(b, a, ab);
    sub(c, a, ac);
    sub(p, a, ap);
    double v, w;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    double bp[3], cp[3];
    sub(p, b, bp);
    sub(p, c, cp);
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    const double vc = d1*d4 - d3*d2, vb = d5*d2 - d1*d6, va = d3*d6 - d5*d4;
    if (d1 <= 0 && d2 <= 0)                     // vertex a
    {
        v = 0;
        w = 0;
    }
    else if (d3 >= 0 && d4 <= d3)               // vertex b
    {
        v = 1;
        w = 0;
    }
    else if (d6 >= 0 && d5 <= d6)               // vertex c
    {
        v = 0;
        w = 1;
    }
    else if (vc <= 0 && d1 >= 0 && d3 <= 0)     // edge ab
    {
        v = d1/(d1 - d3);
        w = 0;
    }
    else if (vb <= 0 && d2 >= 0 && d6 <= 0)     // edge ac
    {
        v = 0;
        w = d2/(d2 - d6);
    }
    else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)   // edge bc
    {
        w = (d4 - d3)/((d4 - d3) + (d5 - d6));
        v = 1 - w;
    }
    else                                        // face
    {
        const double s = 1/(va + vb + vc);
        v = vb*s;
        w = vc*s;
    }
    for (int k = 0; k < 3; ++k)
    {
        x[k] = a[k] + v*ab[k] + w*ac[k] - p[k];
    }
    return dot(x, x);
}

// One Embree device of one thread for the process, as an application
// keeps one: created on first use, released at exit.
RTCDevice sharedDevice()
{
    struct Holder
    {
        RTCDevice device = rtcNewDevice("threads=1");
        ~Holder()
        {
            if (device) rtcReleaseDevice(device);
        }
    };
    static Holder holder;
    return holder.device;
}

// Embree's hierarchy and query point are single precision: a radius is
// rounded up by slack, a few single-precision units of the coordinates
// (querySlack), so that nothing nearer than the best found is culled.
float roundUp(double d, double slack)
{
    return std::nextafter(static_cast<float>(d + slack), HUGE_VALF);
}

double querySlack(const double p[3], double extent)
{
    return 4*FLT_EPSILON*(extent + std::sqrt(dot(p, p)));
}

RTCPointQuery pointQuery(const double p[3], double radius, double slack)
{
    RTCPointQuery pq;
    pq.x = static_cast<float>(p[0]);
    pq.y = static_cast<float>(p[1]);
    pq.z = static_cast<float>(p[2]);
    pq.time = 0;
    pq.radius = roundUp(radius, slack);
    return pq;
}

// What both Embree references hold: the process's device, their scene
// (released with them), and the largest coordinate magnitude of what it
// holds (of the query slack).
class EmbreeScene : public bench_reference
{
protected:
    EmbreeScene()
    {
        device_ = sharedDevice();
        if (!device_)
        {
            throw std::runtime_error("rtcNewDevice failed");
        }
        scene_ = rtcNewScene(device_);
    }

    ~EmbreeScene() override
    {
        if (scene_) rtcReleaseScene(scene_);
    }

    // Attach geometry g (released) and commit the scene.
    void commit(RTCGeometry g)
    {
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene_, g);
        rtcReleaseGeometry(g);
        rtcCommitScene(scene_);
        if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
        {
            throw std::runtime_error(error("rtcCommitScene"));
        }
    }

    std::string error(const char *what) const
    {
        char text[128];
        std::snprintf(text, sizeof text, "%s: Embree error %d", what,
                      static_cast<int>(rtcGetDeviceError(device_)));
        return text;
    }

    double extent_ = 0;
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
};

class EmbreeReference : public EmbreeScene
{
public:
    EmbreeReference(const double *x, size_t np, const int32_t *tri, size_t nt)
    :
        points_(x, x + 3*np),
        triangles_(tri, tri + 3*nt)
    {
        RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        float *v = static_cast<float *>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3*sizeof(float), np));
        unsigned *idx = static_cast<unsigned *>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3*sizeof(unsigned), nt));
        if (!v || !idx)
        {
            rtcReleaseGeometry(g);
            throw std::runtime_error(error("rtcSetNewGeometryBuffer"));
        }
        double extent = 0;
        for (size_t i = 0; i < 3*np; ++i)
        {
            v[i] = static_cast<float>(x[i]);
            extent = std::max(extent, std::fabs(x[i]));
        }
        for (size_t i = 0; i < 3*nt; ++i)
        {
            idx[i] = static_cast<unsigned>(tri[i]);
        }
        extent_ = extent;
        commit(g);
    }

    long distances(const double *q, long n, double radius, int warm,
                   double *out) const override
    {
        long missed = 0;
        unsigned last = RTC_INVALID_GEOMETRY_ID;
        for (long i = 0; i < n; ++i)
        {
            Query query;
            query.self = this;
            query.p = q + 3*i;
            query.best_dist2 = HUGE_VAL;
            query.best = RTC_INVALID_GEOMETRY_ID;
            query.slack = querySlack(query.p, extent_);
            RTCPointQuery pq = pointQuery(query.p, radius, query.slack);
            if (warm && last != RTC_INVALID_GEOMETRY_ID)
            {
                query.best = last;
                query.best_dist2 = dist2(query.p, last);
                pq.radius = std::min(pq.radius, roundUp(std::sqrt(query.best_dist2), query.slack));
            }
            RTCPointQueryContext context;
            rtcInitPointQueryContext(&context);
            rtcPointQuery(scene_, &pq, &context, closest, &query);
            if (query.best_dist2 == HUGE_VAL)
            {
                ++missed;
                out[i] = radius;
            }
            else
            {
                out[i] = std::sqrt(query.best_dist2);
            }
            last = query.best;
        }
        return missed;
    }

private:
    struct Query
    {
        const EmbreeReference *self;
        const double *p;
        double best_dist2;
        unsigned best;          // the nearest triangle so far
        double slack;
    };

    double dist2(const double p[3], unsigned t) const
    {
        const int32_t *v = &triangles_[3*static_cast<size_t>(t)];
        return triangleDist2(p, &points_[3*v[0]], &points_[3*v[1]], &points_[3*v[2]]);
    }

    // The point-query callback: double distance to the triangle, the
    // nearest kept, the radius shrunk to it (true: the radius changed).
    static bool closest(RTCPointQueryFunctionArguments *args)
    {
        Query *query = static_cast<Query *>(args->userPtr);
        const double d2 = query->self->dist2(query->p, args->primID);
        if (d2 >= query->best_dist2)
        {
            return false;
        }
        query->best_dist2 = d2;
        query->best = args->primID;
        const float radius = roundUp(std::sqrt(d2), query->slack);
        if (radius < args->query->radius)
        {
            args->query->radius = radius;
            return true;
        }
        return false;
    }

    std::vector<double> points_;
    std::vector<int32_t> triangles_;
};

// Embree's hierarchy over the patches of a surface of ours: one user
// geometry whose primitives are the patches, bounded by their control-net
// boxes (rounded outward to single precision); the point-query callback
// projects on each patch Embree reaches with ng_project_candidate (our
// candidate test, lower bounds and Newton), keeps the nearest and shrinks
// the radius to it; the winner's answer (normal, gap, foot) is then
// filled by ng_projection_at, as ours fills it.
class EmbreePatchReference : public EmbreeScene
{
public:
    explicit EmbreePatchReference(const ng_surface *s)
    :
        surface_(s)
    {
        size_t nt = ng_surface_n_triangles(s);
        RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(nt));
        rtcSetGeometryUserData(g, this);
        rtcSetGeometryBoundsFunction(g, bounds, this);
        commit(g);
        for (size_t t = 0; t < nt; ++t)
        {
            double lo[3], hi[3];
            ng_patch_box(s, static_cast<ng_index>(t), lo, hi);
            for (int i = 0; i < 3; ++i)
            {
                extent_ = std::max(extent_, std::max(std::fabs(lo[i]), std::fabs(hi[i])));
            }
        }
    }

    long distances(const double *q, long n, double radius, int warm,
                   double *out) const override
    {
        long missed = 0;
        unsigned last = RTC_INVALID_GEOMETRY_ID;
        for (long i = 0; i < n; ++i)
        {
            Query query;
            query.self = this;
            query.p = q + 3*i;
            query.best = radius;
            query.found = RTC_INVALID_GEOMETRY_ID;
            query.slack = querySlack(query.p, extent_);
            RTCPointQuery pq = pointQuery(query.p, radius, query.slack);
            if (warm && last != RTC_INVALID_GEOMETRY_ID)
            {
                double d = ng_project_candidate(surface_, static_cast<ng_index>(last),
                                                query.p, radius, nullptr, query.st);
                if (d < radius)
                {
                    query.best = d;
                    query.found = last;
                    pq.radius = roundUp(d, query.slack);
                }
            }
            RTCPointQueryContext context;
            rtcInitPointQueryContext(&context);
            rtcPointQuery(scene_, &pq, &context, closest, &query);
            if (query.found == RTC_INVALID_GEOMETRY_ID)
            {
                ++missed;
                out[i] = query.best;
            }
            else
            {
                // the winner's normal, gap and foot, as ours gives them
                ng_projection answer;
                ng_projection_at(surface_, static_cast<ng_index>(query.found), query.p,
                                 query.st, nullptr, &answer);
                out[i] = answer.distance;
            }
            last = query.found;
        }
        return missed;
    }

private:
    struct Query
    {
        const EmbreePatchReference *self;
        const double *p;
        double best;            // the distance to the nearest patch so far
        unsigned found;         // that patch
        double st[2];           // and its point
        double slack;
    };

    static float outward(double x, int dir)
    {
        float f = static_cast<float>(x);
        return std::nextafter(f, dir < 0 ? -HUGE_VALF : HUGE_VALF);
    }

    static void bounds(const RTCBoundsFunctionArguments *args)
    {
        const EmbreePatchReference *self =
            static_cast<const EmbreePatchReference *>(args->geometryUserPtr);
        double lo[3], hi[3];
        ng_patch_box(self->surface_, static_cast<ng_index>(args->primID), lo, hi);
        RTCBounds *b = args->bounds_o;
        b->lower_x = outward(lo[0], -1);
        b->lower_y = outward(lo[1], -1);
        b->lower_z = outward(lo[2], -1);
        b->upper_x = outward(hi[0], 1);
        b->upper_y = outward(hi[1], 1);
        b->upper_z = outward(hi[2], 1);
    }

    static bool closest(RTCPointQueryFunctionArguments *args)
    {
        Query *query = static_cast<Query *>(args->userPtr);
        if (args->primID == query->found)
        {
            return false;
        }
        double st[2];
        double d = ng_project_candidate(query->self->surface_,
                                        static_cast<ng_index>(args->primID), query->p,
                                        query->best, nullptr, st);
        if (!(d < query->best))
        {
            return false;
        }
        query->st[0] = st[0];
        query->st[1] = st[1];
        query->best = d;
        query->found = args->primID;
        const float radius = roundUp(d, query->slack);
        if (radius < args->query->radius)
        {
            args->query->radius = radius;
            return true;
        }
        return false;
    }

    const ng_surface *surface_;
};

} // namespace


extern "C" bench_reference *bench_reference_build_patches(const ng_surface *surface,
                                                          char *error, size_t error_size)
{
    try
    {
        return new EmbreePatchReference(surface);
    }
    catch (const std::exception &e)
    {
        std::snprintf(error, error_size, "Embree over our patches: %s", e.what());
        return nullptr;
    }
}

extern "C" bench_reference *bench_reference_build(bench_engine engine, const double *points,
                                                  size_t n_points, const int32_t *triangles,
                                                  size_t n_triangles, char *error,
                                                  size_t error_size)
{
    try
    {
        if (engine == BENCH_CGAL)
        {
            return new CgalReference(points, triangles, n_triangles);
        }
        return new EmbreeReference(points, n_points, triangles, n_triangles);
    }
    catch (const std::exception &e)
    {
        std::snprintf(error, error_size, "%s: %s", bench_engine_name(engine), e.what());
        return nullptr;
    }
}

extern "C" long bench_reference_distances(const bench_reference *reference,
                                          const double *queries, long n_queries,
                                          double radius, int warm, double *distances)
{
    return reference->distances(queries, n_queries, radius, warm, distances);
}

extern "C" void bench_reference_destroy(bench_reference *reference)
{
    delete reference;
}

extern "C" const char *bench_engine_name(bench_engine engine)
{
    return engine == BENCH_CGAL ? "CGAL" : "Embree";
}
