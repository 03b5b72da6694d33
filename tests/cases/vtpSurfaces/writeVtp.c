/*
 * writeVtp - a VTK XML PolyData file in one of the encodings VTK and
 * OpenFOAM write, for the vtpSurfaces test of nagataVtpReader.
 *
 *     writeVtp mesh.txt out.vtp FORMAT HEADER ZLIB
 *
 * mesh.txt: "np nt", np lines "x y z", nt lines "a b c" (from 1); the point
 * normals are radial about the z axis (x, y, 0)/r.  FORMAT: ascii, binary
 * (header and data as two base64 streams, as VTK writes), joint (one base64
 * stream, as OpenFOAM writes), raw (appended raw), base64 (appended base64);
 * HEADER: UInt32 or UInt64; ZLIB: 0 or 1 (vtkZLibDataCompressor, blocks of
 * 64 bytes so that arrays span several blocks).  Points and normals Float64,
 * connectivity and offsets Int64.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

static const char *format;
static int header8, compress_data;
static FILE *out;
static unsigned char *appended;
static size_t n_appended, cap_appended;

static void b64(const unsigned char *p, size_t n, FILE *f)
{
    static const char *a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (size_t i = 0; i < n; i += 3)
    {
        unsigned v = p[i] << 16 | (i + 1 < n ? p[i + 1] << 8 : 0) | (i + 2 < n ? p[i + 2] : 0);
        fputc(a[v >> 18 & 63], f);
        fputc(a[v >> 12 & 63], f);
        fputc(i + 1 < n ? a[v >> 6 & 63] : '=', f);
        fputc(i + 2 < n ? a[v & 63] : '=', f);
    }
}

static void put_int(unsigned char *h, size_t *len, uint64_t v)
{
    if (header8) { memcpy(h + *len, &v, 8); *len += 8; }
    else { uint32_t w = (uint32_t)v; memcpy(h + *len, &w, 4); *len += 4; }
}

/* the header and the (compressed) data of one array */
static void encode(const unsigned char *data, size_t n, unsigned char **head, size_t *nh,
                   unsigned char **body, size_t *nb)
{
    *head = malloc(8*(3 + n/64 + 2));
    *nh = 0;
    if (!compress_data)
    {
        put_int(*head, nh, n);
        *body = malloc(n + 1);
        memcpy(*body, data, n);
        *nb = n;
        return;
    }
    size_t blocks = (n + 63)/64, last = n%64;
    put_int(*head, nh, blocks);
    put_int(*head, nh, 64);
    put_int(*head, nh, last);
    *body = malloc(blocks*(compressBound(64) + 1));
    *nb = 0;
    for (size_t b = 0; b < blocks; ++b)
    {
        uLongf size = compressBound(64);
        size_t len = b + 1 == blocks && last ? last : 64;
        compress(*body + *nb, &size, data + 64*b, len);
        *nb += size;
        put_int(*head, nh, size);
    }
}

static void array(const char *type, const char *name, int comps, const void *data, size_t n)
{
    fprintf(out, "        <DataArray type='%s' Name='%s' NumberOfComponents='%d' format='%s'",
            type, name, comps, !strcmp(format, "raw") || !strcmp(format, "base64") ? "appended"
            : !strcmp(format, "ascii") ? "ascii" : "binary");
    if (!strcmp(format, "ascii"))
    {
        fprintf(out, ">\n");
        size_t count = n/8;
        for (size_t i = 0; i < count; ++i)
        {
            if (type[0] == 'F') fprintf(out, "%.17g ", ((const double *)data)[i]);
            else fprintf(out, "%lld ", (long long)((const int64_t *)data)[i]);
        }
        fprintf(out, "\n        </DataArray>\n");
        return;
    }
    unsigned char *head, *body;
    size_t nh, nb;
    encode(data, n, &head, &nh, &body, &nb);
    if (!strcmp(format, "binary") || !strcmp(format, "joint"))
    {
        fprintf(out, ">\n");
        if (!strcmp(format, "binary"))
        {
            b64(head, nh, out);
            b64(body, nb, out);
        }
        else
        {
            unsigned char *both = malloc(nh + nb);
            memcpy(both, head, nh);
            memcpy(both + nh, body, nb);
            b64(both, nh + nb, out);
            free(both);
        }
        fprintf(out, "\n        </DataArray>\n");
    }
    else
    {
        fprintf(out, " offset='%zu'/>\n", n_appended);
        FILE *m = NULL;
        char *text = NULL;
        size_t len = 0;
        if (!strcmp(format, "base64"))
        {
            m = open_memstream(&text, &len);
            b64(head, nh, m);
            b64(body, nb, m);
            fclose(m);
        }
        size_t add = text ? len : nh + nb;
        if (n_appended + add > cap_appended)
        {
            cap_appended = 2*(n_appended + add);
            appended = realloc(appended, cap_appended);
        }
        if (text) memcpy(appended + n_appended, text, len);
        else { memcpy(appended + n_appended, head, nh); memcpy(appended + n_appended + nh, body, nb); }
        n_appended += add;
        free(text);
    }
    free(head);
    free(body);
}

int main(int argc, char **argv)
{
    if (argc != 6) { fprintf(stderr, "usage: writeVtp mesh.txt out.vtp FORMAT HEADER ZLIB\n"); return 1; }
    FILE *in = fopen(argv[1], "r");
    size_t np, nt;
    if (!in || fscanf(in, "%zu %zu", &np, &nt) != 2) return 1;
    double *x = malloc(24*np), *n = malloc(24*np);
    int64_t *conn = malloc(24*nt), *offs = malloc(8*nt);
    for (size_t i = 0; i < np; ++i)
    {
        if (fscanf(in, "%lf %lf %lf", x + 3*i, x + 3*i + 1, x + 3*i + 2) != 3) return 1;
        double r = hypot(x[3*i], x[3*i + 1]);
        n[3*i] = x[3*i]/r; n[3*i + 1] = x[3*i + 1]/r; n[3*i + 2] = 0;
    }
    for (size_t t = 0; t < nt; ++t)
    {
        long long a, b, c;
        if (fscanf(in, "%lld %lld %lld", &a, &b, &c) != 3) return 1;
        conn[3*t] = a - 1; conn[3*t + 1] = b - 1; conn[3*t + 2] = c - 1;
        offs[t] = 3*(t + 1);
    }
    fclose(in);
    format = argv[3];
    header8 = !strcmp(argv[4], "UInt64");
    compress_data = atoi(argv[5]);
    out = fopen(argv[2], "w");
    fprintf(out, "<?xml version='1.0'?>\n<VTKFile type='PolyData' version='1.0' byte_order='LittleEndian'"
            " header_type='%s'%s>\n  <PolyData>\n    <Piece NumberOfPoints='%zu' NumberOfPolys='%zu'>\n",
            argv[4], compress_data ? " compressor='vtkZLibDataCompressor'" : "", np, nt);
    fprintf(out, "      <PointData Normals='Normals'>\n");
    array("Float64", "Normals", 3, n, 24*np);
    fprintf(out, "      </PointData>\n      <Points>\n");
    array("Float64", "Points", 3, x, 24*np);
    fprintf(out, "      </Points>\n      <Polys>\n");
    array("Int64", "connectivity", 1, conn, 24*nt);
    array("Int64", "offsets", 1, offs, 8*nt);
    fprintf(out, "      </Polys>\n    </Piece>\n  </PolyData>\n");
    if (n_appended)
    {
        fprintf(out, "  <AppendedData encoding='%s'>\n   _", !strcmp(format, "raw") ? "raw" : "base64");
        fwrite(appended, 1, n_appended, out);
        fprintf(out, "\n  </AppendedData>\n");
    }
    fprintf(out, "</VTKFile>\n");
    fclose(out);
    return 0;
}
