/*
 * nagata/nagata.h - the whole public API of the nagata core (libnagata).
 *
 *   status.h   ng_status and ng_strerror
 *   surface.h  building a smoothed surface from points and triangles
 *   patch.h    Nagata edge coefficients, patch evaluation, boxes
 *   project.h  candidate search and closest-point projection
 *   contact.h  penalty normal contact and Coulomb friction at a point
 *   body.h     the deformable body's boundary smoothed: true face centres
 */
#ifndef NAGATA_NAGATA_H
#define NAGATA_NAGATA_H

#include "nagata/status.h"
#include "nagata/surface.h"
#include "nagata/patch.h"
#include "nagata/project.h"
#include "nagata/contact.h"
#include "nagata/body.h"

#endif
