/*
 * UD factor algorithms. U is stored by columns (ut[j][i] = U_ij) so that the inner loops of
 * Bierman's update and of the Gram-Schmidt sweep run over contiguous memory.
 */
#include "math/ud.h"

#include "math/numeric.h"

#include <string.h>

/* rows[r] += c * (F x)[r] for the head rows r, x given by its rows (head: xh, tail: ut^T) */
static void add_f_times(const ta_sparse *F, ta_real c, ta_real xh[TA_NY][TA_NX],
                        ta_real (*ut)[TA_NX], ta_real rows[TA_NY][TA_NX])
{
    int k, j;
    for (k = 0; k < F->n; ++k) {
        const int r = F->row[k], col = F->col[k];
        const ta_real v = c * F->val[k];
        if (col < TA_NY) {
            for (j = 0; j < TA_NX; ++j) {
                rows[r][j] += v * xh[col][j];
            }
        } else {
            for (j = col; j < TA_NX; ++j) {   /* row col of U: U_col,j = ut[j][col] */
                rows[r][j] += v * ut[j][col];
            }
        }
    }
}

void ta_ud_time_update(ta_ud *p, ta_work *wk, const ta_sparse *F, ta_real dt,
                       const ta_real qdt[TA_NY])
{
    /* Phi = I + dt F + dt^2/2 F^2 = I + dt F (I + dt/2 F): second order, so that a batch of
     * epochs (or a gap) costs no accuracy in the velocity-tilt-drift chain. F has no tail rows,
     * so Phi U differs from U in the head rows only: a = U_head, b = (I + dt/2 F) U (head),
     * Phi U (head) = a + dt F [b; U_tail].
     * Then W = [Phi_yy U_yy | G], weights [D_y | qdt of the noisy states]: W Dw W^T is the new
     * P_yy - P_yz P_zz^-1 P_zy, and Phi_yy U_yz + Phi_yz U_zz is the new U_yz. G has a unit
     * column per noisy state in state order, so row i only ever holds noise columns of states
     * >= i (it receives rows j > i only), from gcol[i]; lo[i] is the first possibly nonzero
     * column of row i in the Phi U part. */
    enum { NW = 2 * TA_NY };
    ta_real (*ut)[TA_NX] = p->ut;
    ta_real *d = p->d;
    ta_real (*a)[TA_NX] = wk->a, (*b)[TA_NX] = wk->b, (*w)[NW] = wk->w;
    ta_real dw[NW], t[NW];
    int lo[TA_NY], gcol[TA_NY];
    int i, j, k, nw = TA_NY;
    memset(wk->a, 0, sizeof wk->a);
    memset(wk->w, 0, sizeof wk->w);
    for (i = 0; i < TA_NY; ++i) {
        for (k = i; k < TA_NX; ++k) {
            a[i][k] = ut[k][i];
        }
    }
    memcpy(wk->b, wk->a, sizeof wk->b);
    add_f_times(F, dt / 2, a, ut, b);
    for (i = 0; i < TA_NY; ++i) {
        lo[i] = i;
        dw[i] = d[i];
        gcol[i] = nw;
        if (qdt[i] > 0) {
            w[i][nw] = 1;
            dw[nw++] = qdt[i];
        }
    }
    add_f_times(F, dt, b, ut, a);   /* a = Phi U, head rows */
    for (i = 0; i < TA_NY; ++i) {
        for (k = 0; k < TA_NY; ++k) {
            w[i][k] = a[i][k];
            if (k < lo[i] && a[i][k] != 0) {
                lo[i] = k;
            }
        }
        for (k = TA_NY; k < TA_NX; ++k) {
            ut[k][i] = a[i][k];
        }
    }
    for (j = TA_NY - 1; j >= 0; --j) {
        const int lj = lo[j], g = gcol[j];
        ta_real s = 0, inv;
        for (k = lj; k < TA_NY; ++k) {
            t[k] = w[j][k] * dw[k];
            s += t[k] * w[j][k];
        }
        for (k = g; k < nw; ++k) {
            t[k] = w[j][k] * dw[k];
            s += t[k] * w[j][k];
        }
        d[j] = s;
        inv = s > 0 ? 1 / s : 0;
        for (i = 0; i < j; ++i) {
            ta_real c = 0;
            for (k = lj; k < TA_NY; ++k) {
                c += w[i][k] * t[k];
            }
            for (k = g; k < nw; ++k) {
                c += w[i][k] * t[k];
            }
            c *= inv;
            ut[j][i] = c;
            for (k = lj; k < TA_NY; ++k) {
                w[i][k] -= c * w[j][k];
            }
            for (k = g; k < nw; ++k) {
                w[i][k] -= c * w[j][k];
            }
            if (lj < lo[i]) {
                lo[i] = lj;
            }
        }
        ut[j][j] = 1;
    }
}

ta_real ta_ud_prepare(const ta_ud *p, const int *idx, const ta_real *val, int m, ta_real r,
                      ta_ud_meas *z)
{
    /* f = U^T h: f_j = sum_i U_ij h_i over the nonzeros i <= j; v = D f */
    ta_real s = r;
    int j, k;
    for (j = 0; j < TA_NX; ++j) {
        ta_real fj = 0;
        for (k = 0; k < m; ++k) {
            fj += p->ut[j][idx[k]] * val[k];   /* zero where idx[k] > j */
        }
        z->f[j] = fj;
        z->v[j] = p->d[j] * fj;
        s += fj * z->v[j];
    }
    z->r = r;
    z->s = s;
    return s;
}

ta_real ta_ud_update(ta_ud *p, const ta_ud_meas *z, ta_real k[TA_NX])
{
    ta_real (*ut)[TA_NX] = p->ut;
    ta_real *d = p->d;
    const ta_real *f = z->f, *v = z->v;
    ta_real alpha = z->r;
    int i, j;
    for (j = 0; j < TA_NX; ++j) {
        const ta_real prev = alpha;
        if (f[j] == 0) {    /* column j untouched by h: nothing to do */
            k[j] = 0;
            continue;
        }
        alpha = prev + f[j] * v[j];
        {
            const ta_real lambda = -f[j] / prev, vj = v[j];
            ta_real *col = ut[j];
            d[j] *= prev / alpha;
            for (i = 0; i < j; ++i) {
                const ta_real uij = col[i];
                col[i] = uij + lambda * k[i];
                k[i] += uij * vj;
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
    ta_real a[TA_NX];
    int j, k;
    for (j = 0; j < TA_NX; ++j) {
        a[j] = (j == i) ? 1 : 0;
    }
    for (j = i; j >= 0; --j) {            /* a_j = 0 for j > i: those columns are unchanged */
        const ta_real aj = a[j];
        const ta_real dn = p->d[j] + c * aj * aj;
        const ta_real b = (dn > 0) ? aj * c / dn : 0;
        ta_real *col = p->ut[j];
        if (dn > 0) {
            c = c * p->d[j] / dn;
        }
        p->d[j] = dn;
        if (aj == 0) {
            continue;
        }
        for (k = 0; k < j; ++k) {
            a[k] -= aj * col[k];
            col[k] += b * a[k];
        }
    }
}

void ta_ud_scale_state(ta_ud *p, int i, ta_real s)
{
    /* S U D U^T S = (S U S^-1)(S D S)(S U S^-1)^T: row i of U times s, column i over s */
    int j;
    for (j = i + 1; j < TA_NX; ++j) {
        p->ut[j][i] *= s;
    }
    for (j = 0; j < i; ++j) {
        p->ut[i][j] /= s;
    }
    p->d[i] *= s * s;
}

ta_real ta_ud_element(const ta_ud *p, int i, int j)
{
    const int k0 = i > j ? i : j;
    ta_real e = 0;
    int k;
    for (k = k0; k < TA_NX; ++k) {
        e += p->ut[k][i] * p->d[k] * p->ut[k][j];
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

uint32_t ta_ud_bound(ta_ud *p, const ta_real vmin[TA_NX], const ta_real vmax[TA_NX])
{
    uint32_t n = 0;
    int i;
    for (i = 0; i < TA_NX; ++i) {
        const ta_real v = ta_ud_element(p, i, i);
        if (!(p->d[i] > 0) || !ta_finite(v)) {
            int j;   /* a broken factor: the state restarts uncorrelated at its floor */
            n++;
            for (j = 0; j < TA_NX; ++j) {
                if (j > i) {
                    p->ut[j][i] = 0;
                } else if (j < i) {
                    p->ut[i][j] = 0;
                }
            }
            p->d[i] = vmin[i];
        } else if (v < vmin[i]) {
            n++;
            ta_ud_add_variance(p, i, vmin[i] - v);
        } else if (v > vmax[i]) {
            n++;
            ta_ud_scale_state(p, i, ta_sqrt(vmax[i] / v));
        }
    }
    return n;
}

void ta_ud_add_pending(ta_ud *p, ta_real pending[TA_NX])
{
    int i;
    for (i = TA_NY; i < TA_NX; ++i) {
        if (pending[i] > 0) {
            ta_ud_add_variance(p, i, pending[i]);
            pending[i] = 0;
        }
    }
}

void ta_ud_fuse(ta_ud *p, ta_work *wk, ta_real x[TA_NX], const int *idx, const ta_real *val,
                int m, ta_real innov, ta_real r)
{
    int i;
    ta_ud_prepare(p, idx, val, m, r, &wk->z);
    ta_ud_update(p, &wk->z, wk->kg);
    for (i = 0; i < TA_NX; ++i) {
        x[i] += wk->kg[i] * innov;
    }
}
