/*
 * status.c - messages for ng_status.
 */
#include "nagata/status.h"

const char *ng_strerror(ng_status status)
{
    static const char *const messages[NG_STATUS_COUNT] = {
        [NG_OK] = "success",
        [NG_ERR_INVALID] = "invalid argument",
        [NG_ERR_NONFINITE] = "non-finite coordinate or normal",
        [NG_ERR_INDEX] = "triangle point index out of range",
        [NG_ERR_ZERO_AREA] = "zero-area triangle",
        [NG_ERR_UNUSED_POINT] = "point used by no triangle",
        [NG_ERR_NONMANIFOLD] = "edge shared by more than two triangles",
        [NG_ERR_ORIENTATION] = "neighbouring triangles oriented inconsistently",
        [NG_ERR_DUPLICATE] = "triangle with the same three points as another",
        [NG_ERR_DEGENERATE] = "zero-length supplied normal",
        [NG_ERR_NOMEM] = "out of memory",
        [NG_ERR_MAXITER] = "Newton iteration limit reached",
        [NG_NOT_FOUND] = "no surface within the search radius",
        [NG_ERR_TOO_LARGE] = "more triangles than a surface holds (2^27 - 1: the search hierarchy's leaf references)",
    };
    if ((int)status < 0 || status >= NG_STATUS_COUNT || !messages[status])
    {
        return "unknown status";
    }
    return messages[status];
}
