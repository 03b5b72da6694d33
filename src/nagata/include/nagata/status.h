/*
 * nagata/status.h - every outcome of the nagata core, and its message.
 *
 * The core never prints, aborts or exits: each call returns one of these and
 * the caller (the OpenFOAM layer, a utility, a test) decides what to do.
 */
#ifndef NAGATA_STATUS_H
#define NAGATA_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ng_status
{
    NG_OK = 0,
    NG_ERR_INVALID,         /* invalid argument: NULL pointer, count, config value */
    NG_ERR_NONFINITE,       /* a coordinate or normal is NaN or infinite */
    NG_ERR_INDEX,           /* a triangle refers to a point that does not exist */
    NG_ERR_ZERO_AREA,       /* a triangle has (numerically) zero area */
    NG_ERR_UNUSED_POINT,    /* a point belongs to no triangle */
    NG_ERR_NONMANIFOLD,     /* an edge is shared by more than two triangles */
    NG_ERR_ORIENTATION,     /* neighbouring triangles are oriented inconsistently */
    NG_ERR_DUPLICATE,       /* two triangles have the same three points */
    NG_ERR_DEGENERATE,      /* a supplied normal has zero length */
    NG_ERR_NOMEM,           /* out of memory */
    NG_ERR_MAXITER,         /* Newton reached its iteration limit (result still finite) */
    NG_NOT_FOUND,           /* no surface within the search radius */
    NG_ERR_TOO_LARGE,       /* more triangles than a surface holds (NG_MAX_TRIANGLES) */
    NG_STATUS_COUNT
} ng_status;

/* A static, human-readable message for a status ("unknown status" if out of
 * range). */
const char *ng_strerror(ng_status status);

#ifdef __cplusplus
}
#endif

#endif
