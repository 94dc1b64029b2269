/* pc_lapack.h -- private: the LAPACK routines the library calls, declared
 * once, each with the hidden string-length arguments (size_t, one per
 * character argument) that gfortran-compiled LAPACK expects after the
 * visible ones; OpenBLAS's own C builds ignore them.  Matrices are
 * column-major: a row-major upper triangle (as cblas_dsyrk CblasRowMajor
 * CblasUpper writes it) is LAPACK's column-major lower one, uplo "L". */
#ifndef PC_LAPACK_H
#define PC_LAPACK_H

#include <stddef.h>

/* Cholesky factorisation A = L L' of a symmetric positive definite matrix
 * (info > 0: not positive definite), and the solve with that factor. */
void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info,
             size_t uplo_len);
void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a,
             const int *lda, double *b, const int *ldb, int *info, size_t uplo_len);

/* Solve A X = B for a symmetric positive definite A by its Cholesky
 * factorisation (A overwritten by the factor, B by X; info > 0: not positive
 * definite). */
void dposv_(const char *uplo, const int *n, const int *nrhs, double *a, const int *lda, double *b,
            const int *ldb, int *info, size_t uplo_len);

/* Inverse of a triangular matrix in place (info > 0: singular). */
void dtrtri_(const char *uplo, const char *diag, const int *n, double *a, const int *lda,
             int *info, size_t uplo_len, size_t diag_len);

/* Solve a symmetric positive definite tridiagonal system by its L D L'
 * factorisation (info > 0: not positive definite). */
void dptsv_(const int *n, const int *nrhs, double *d, double *e, double *b, const int *ldb,
            int *info);

/* Eigenvalues only of a symmetric tridiagonal matrix (Pal-Walker-Kahan QL/QR). */
void dsterf_(const int *n, double *d, double *e, int *info);

/* Least squares by a QR factorisation of the full-rank m x n matrix A. */
void dgels_(const char *trans, const int *m, const int *n, const int *nrhs, double *a,
            const int *lda, double *b, const int *ldb, double *work, const int *lwork,
            int *info, size_t trans_len);

/* Reciprocal condition number of a triangular matrix in the 1- or inf-norm. */
void dtrcon_(const char *norm, const char *uplo, const char *diag, const int *n,
             const double *a, const int *lda, double *rcond, double *work, int *iwork,
             int *info, size_t norm_len, size_t uplo_len, size_t diag_len);

/* Reduction of a symmetric matrix to tridiagonal form, A = Q T Q'. */
void dsytrd_(const char *uplo, const int *n, double *a, const int *lda, double *d,
             double *e, double *tau, double *work, const int *lwork, int *info,
             size_t uplo_len);

/* Multiply a matrix by the Q of dsytrd (or its transpose). */
void dormtr_(const char *side, const char *uplo, const char *trans, const int *m,
             const int *n, const double *a, const int *lda, const double *tau, double *c,
             const int *ldc, double *work, const int *lwork, int *info, size_t side_len,
             size_t uplo_len, size_t trans_len);

/* Eigenvalues (and optionally eigenvectors) of a general real matrix. */
void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda,
            double *wr, double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr,
            double *work, const int *lwork, int *info, size_t jobvl_len, size_t jobvr_len);

/* Cholesky factorisation of a symmetric positive definite matrix. */
void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info,
             size_t uplo_len);

/* Solve with the Cholesky factor of dpotrf. */
void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a,
             const int *lda, double *b, const int *ldb, int *info, size_t uplo_len);

/* Inverse of a symmetric positive definite matrix from its dpotrf factor. */
void dpotri_(const char *uplo, const int *n, double *a, const int *lda, int *info,
             size_t uplo_len);

/* Inverse of a triangular matrix in place. */
void dtrtri_(const char *uplo, const char *diag, const int *n, double *a, const int *lda,
             int *info, size_t uplo_len, size_t diag_len);

/* Selected eigenvalues and eigenvectors of a symmetric matrix (MRRR). */
void dsyevr_(const char *jobz, const char *range, const char *uplo, const int *n, double *a,
             const int *lda, const double *vl, const double *vu, const int *il, const int *iu,
             const double *abstol, int *m, double *w, double *z, const int *ldz, int *isuppz,
             double *work, const int *lwork, int *iwork, const int *liwork, int *info,
             size_t jobz_len, size_t range_len, size_t uplo_len);

/* Eigenvalues and eigenvectors of a symmetric matrix (divide and conquer). */
void dsyevd_(const char *jobz, const char *uplo, const int *n, double *a, const int *lda,
             double *w, double *work, const int *lwork, int *iwork, const int *liwork,
             int *info, size_t jobz_len, size_t uplo_len);

#endif
