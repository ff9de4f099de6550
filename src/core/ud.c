#include "ud.h"

#include <string.h>

#define NW (2 * TA_NX) /* columns of W: Phi U, then one noise column per state */

void ta_ud_time_update(ta_ud *p, const ta_sparse *F, ta_real dt, const ta_real qdt[TA_NX])
{
    ta_real (*u)[TA_NX] = p->u;
    ta_real *d = p->d;
    /* W = [Phi U | diag(1 if noisy)], weights Dw = [d | qdt]; W Dw W^T = Phi P Phi^T + Q.
     * lo[i]: first possibly nonzero column of row i in the Phi U part. The noise column of
     * state i is TA_NX + i and row i only ever receives rows j > i, so its noise part stays
     * within columns TA_NX + i and up. */
    ta_real w[TA_NX][NW], dw[NW], t[NW];
    int lo[TA_NX];
    int i, j, k;
    memset(w, 0, sizeof w);
    for (i = 0; i < TA_NX; ++i) {
        for (k = i; k < TA_NX; ++k) {
            w[i][k] = u[i][k];
        }
        lo[i] = i;
        dw[i] = d[i];
        dw[TA_NX + i] = qdt[i];
        w[i][TA_NX + i] = qdt[i] > 0 ? 1 : 0;
    }
    for (k = 0; k < F->n; ++k) {                 /* Phi U = U + dt F U */
        const int r = F->row[k], c = F->col[k];
        const ta_real v = dt * F->val[k];
        for (j = c; j < TA_NX; ++j) {
            w[r][j] += v * u[c][j];
        }
        if (c < lo[r]) {
            lo[r] = c;
        }
    }
    for (j = TA_NX - 1; j >= 0; --j) {
        const int a = lo[j], g = TA_NX + j;
        ta_real s = 0, inv;
        for (k = a; k < TA_NX; ++k) {
            t[k] = w[j][k] * dw[k];
            s += t[k] * w[j][k];
        }
        for (k = g; k < NW; ++k) {
            t[k] = w[j][k] * dw[k];
            s += t[k] * w[j][k];
        }
        d[j] = s;
        inv = s > 0 ? 1 / s : 0;
        for (i = 0; i < j; ++i) {
            ta_real c = 0;
            for (k = a; k < TA_NX; ++k) {
                c += w[i][k] * t[k];
            }
            for (k = g; k < NW; ++k) {
                c += w[i][k] * t[k];
            }
            c *= inv;
            u[i][j] = c;
            if (c != 0) {
                for (k = a; k < TA_NX; ++k) {
                    w[i][k] -= c * w[j][k];
                }
                for (k = g; k < NW; ++k) {
                    w[i][k] -= c * w[j][k];
                }
                if (a < lo[i]) {
                    lo[i] = a;
                }
            }
        }
        u[j][j] = 1;
    }
}

/* f = U^T h (h sparse), v = D f. Returns h P h^T. */
static ta_real project(const ta_ud *p, const int *idx, const ta_real *val, int m, ta_real f[TA_NX],
                       ta_real v[TA_NX])
{
    ta_real s = 0;
    int j, k;
    for (j = 0; j < TA_NX; ++j) {
        f[j] = 0;
    }
    for (k = 0; k < m; ++k) {
        const int i = idx[k];
        for (j = i; j < TA_NX; ++j) {
            f[j] += p->u[i][j] * val[k];
        }
    }
    for (j = 0; j < TA_NX; ++j) {
        v[j] = p->d[j] * f[j];
        s += f[j] * v[j];
    }
    return s;
}

ta_real ta_ud_innovation_variance(const ta_ud *p, const int *idx, const ta_real *val, int m,
                                  ta_real r)
{
    ta_real f[TA_NX], v[TA_NX];
    return project(p, idx, val, m, f, v) + r;
}

ta_real ta_ud_update(ta_ud *p, const int *idx, const ta_real *val, int m, ta_real r,
                     ta_real k[TA_NX])
{
    ta_real (*u)[TA_NX] = p->u;
    ta_real *d = p->d;
    ta_real f[TA_NX], v[TA_NX], alpha = r;
    int i, j;
    project(p, idx, val, m, f, v);
    for (j = 0; j < TA_NX; ++j) {
        const ta_real prev = alpha;
        if (f[j] == 0 && v[j] == 0) {    /* state untouched by h: nothing to do in column j */
            k[j] = 0;
            continue;
        }
        alpha = prev + f[j] * v[j];
        {
            const ta_real lambda = -f[j] / prev;
            d[j] *= prev / alpha;
            for (i = 0; i < j; ++i) {
                const ta_real uij = u[i][j];
                u[i][j] = uij + lambda * k[i];
                k[i] += uij * v[j];
            }
        }
        k[j] = v[j];
    }
    for (j = 0; j < TA_NX; ++j) {
        k[j] /= alpha;
    }
    return alpha;
}

void ta_ud_add_variance(ta_ud *p, int i, ta_real c)
{
    ta_real (*u)[TA_NX] = p->u;
    ta_real *d = p->d;
    ta_real a[TA_NX];
    int j, k;
    for (j = 0; j < TA_NX; ++j) {
        a[j] = (j == i) ? 1 : 0;
    }
    for (j = i; j >= 0; --j) {            /* a_j = 0 for j > i: those columns are unchanged */
        const ta_real aj = a[j];
        const ta_real dn = d[j] + c * aj * aj;
        const ta_real b = (dn > 0) ? aj * c / dn : 0;
        if (dn > 0) {
            c = c * d[j] / dn;
        }
        d[j] = dn;
        for (k = 0; k < j; ++k) {
            a[k] -= aj * u[k][j];
            u[k][j] += b * a[k];
        }
    }
}

void ta_ud_scale_state(ta_ud *p, int i, ta_real s)
{
    ta_real (*u)[TA_NX] = p->u;
    ta_real *d = p->d;
    /* S U D U^T S = (S U S^-1)(S D S)(S U S^-1)^T */
    int j;
    for (j = i + 1; j < TA_NX; ++j) {
        u[i][j] *= s;
    }
    for (j = 0; j < i; ++j) {
        u[j][i] /= s;
    }
    d[i] *= s * s;
}

ta_real ta_ud_element(const ta_ud *p, int i, int j)
{
    const int k0 = i > j ? i : j;
    ta_real e = 0;
    int k;
    for (k = k0; k < TA_NX; ++k) {
        e += p->u[i][k] * p->d[k] * p->u[j][k];
    }
    return e;
}

void ta_ud_to_cov(const ta_ud *p, ta_real out[TA_NX][TA_NX])
{
    int i, j;
    for (i = 0; i < TA_NX; ++i) {
        for (j = i; j < TA_NX; ++j) {
            out[i][j] = out[j][i] = ta_ud_element(p, i, j);
        }
    }
}
