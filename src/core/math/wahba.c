/* Wahba's problem by Davenport's q-method, and the Jacobi eigen-decomposition it rests on. */
#include "math/wahba.h"

#include <stddef.h>

#include "math/numeric.h"

void ta_sym_eig(int n, ta_real a[4][4], ta_real v[4][4])
{
    int sweep, p, q, k;
    for (p = 0; v != NULL && p < n; ++p) {
        for (q = 0; q < n; ++q) {
            v[p][q] = p == q ? 1 : 0;
        }
    }
    for (sweep = 0; sweep < TA_EIG_SWEEPS; ++sweep) {
        ta_real off = 0, diag = 0;
        for (p = 0; p < n; ++p) {
            diag += a[p][p] * a[p][p];
            for (q = p + 1; q < n; ++q) {
                off += a[p][q] * a[p][q];
            }
        }
        if (!(off > diag * TA_REAL_EPS * TA_REAL_EPS)) {   /* also ends on a non-finite matrix */
            break;
        }
        for (p = 0; p < n; ++p) {
            for (q = p + 1; q < n; ++q) {
                ta_real theta, t, c, s;
                if (ta_fabs(a[p][q]) <= TA_R(1e-30) * (ta_fabs(a[p][p]) + ta_fabs(a[q][q]))) {
                    a[p][q] = a[q][p] = 0;
                    continue;
                }
                /* the rotation that zeroes a[p][q] (Golub and Van Loan, the symmetric Schur) */
                theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
                t = (theta >= 0 ? 1 : -1) / (ta_fabs(theta) + ta_sqrt(theta * theta + 1));
                c = 1 / ta_sqrt(t * t + 1);
                s = t * c;
                for (k = 0; k < n; ++k) {
                    const ta_real akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (k = 0; k < n; ++k) {
                    const ta_real apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (k = 0; v != NULL && k < n; ++k) {
                    const ta_real vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
        }
    }
}

ta_real ta_wahba(const ta_real b[3][3], ta_real q[4])
{
    /* Horn's (1987) form of Davenport's matrix: S = sum b a^T (the mapped vectors first),
     * q^T N q = trace(R^T B) for the R of q */
    ta_real n[4][4], v[4][4], best;
    const ta_real sxx = b[0][0], sxy = b[1][0], sxz = b[2][0];
    const ta_real syx = b[0][1], syy = b[1][1], syz = b[2][1];
    const ta_real szx = b[0][2], szy = b[1][2], szz = b[2][2];
    int j, k, jb = 0;
    n[0][0] = sxx + syy + szz;
    n[0][1] = n[1][0] = syz - szy;
    n[0][2] = n[2][0] = szx - sxz;
    n[0][3] = n[3][0] = sxy - syx;
    n[1][1] = sxx - syy - szz;
    n[1][2] = n[2][1] = sxy + syx;
    n[1][3] = n[3][1] = szx + sxz;
    n[2][2] = -sxx + syy - szz;
    n[2][3] = n[3][2] = syz + szy;
    n[3][3] = -sxx - syy + szz;
    ta_sym_eig(4, n, v);
    best = n[0][0];
    for (j = 1; j < 4; ++j) {
        if (n[j][j] > best) {
            best = n[j][j];
            jb = j;
        }
    }
    for (k = 0; k < 4; ++k) {
        q[k] = v[k][jb];
    }
    if (q[0] < 0) {   /* the same rotation; a scalar part >= 0 for a deterministic sign */
        for (k = 0; k < 4; ++k) {
            q[k] = -q[k];
        }
    }
    return best;
}
