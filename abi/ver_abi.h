/*
 * ver_abi.h - the Fortran-ABI hooks of the VER two-phase porous material model
 * (SPEC sections 4 and 5; full description with the call sequence in docs/abi.md).
 *
 * A Fortran hydrocode (CTH or the project's mock host) links against libver and calls
 * these routines at fixed points of its cycle. The conventions follow Sandia's "Model
 * Interface Guidelines" (MIG, SAND96-2000), as CTH-era user models do.
 *
 * ---- Calling convention (assumptions about the host, each one stated) ------------------
 *  A1  Names: lower case with one trailing underscore (gfortran's default mangling; ifort on
 *      Linux gives the same). A Fortran host calls UINEP(...) and links uinep_.
 *  A2  Every argument is passed by reference (a pointer), except the hidden lengths of
 *      CHARACTER arguments, which gfortran (>= 8) and ifort append by value, as size_t, after
 *      all other arguments and in the order of the CHARACTER arguments (type ver_strlen).
 *      Procedure arguments (VERREG) are passed as code addresses, as Fortran does.
 *  A3  INTEGER is the default 4-byte Fortran INTEGER (C int): a host compiled with -i8 /
 *      -fdefault-integer-8 must not use these routines. REAL values are DOUBLE PRECISION
 *      (8 bytes, C double). VERABI returns the sizes so that a host can check them.
 *  A4  Arrays are column-major, indexed from 1 in every table below (Fortran A(k) is C
 *      a[k-1]); a block array X(6,NBLK) holds cell i's 6 values at x[6*(i-1) .. 6*i-1].
 *  A5  Host units are CTH's: cgs (cm, g, s) with temperature in eV (1 eV = 11604.51812 K).
 *      Every value crossing this interface is in host units, except UI, which holds the
 *      VP_data values exactly as read (model input units: cm, g, 10 us, K; LGEP1/LGEP2 are
 *      decimal logarithms of a rate in 1/s and cannot be converted linearly). The host must
 *      not convert UI. Inside the library everything is in model units (common/units.hpp).
 *  A6  Stress is positive in tension. Full symmetric tensors use the 6-component order
 *      11, 22, 33, 12, 23, 31 (VER_T6_*); D12, D23, D31 are tensor components
 *      (du1/dx2 + du2/dx1)/2, not engineering shears. Symmetric deviators stored as extra
 *      variables use the 5-component order 11, 22, 12, 23, 31 with 33 = -(11 + 22) (VER_D5_*).
 *  A7  Every routine has an INTEGER error code IERR as its last non-hidden argument: 0 is
 *      success (VER_OK), anything else is an error (VER_ERR_*). Nothing throws across this
 *      interface and nothing ends the process: every entry point catches everything. On an
 *      error a routine writes nothing into the host's arrays (block routines: nothing into
 *      the arrays of a failed cell, see below) and never writes a NaN or an infinity.
 *  A8  Messages reach the host through three host routines in the MIG style, registered by
 *      VERREG: LOGMES(MSG) (information), BOMBED(MSG) (a physics call failed on some cells;
 *      the host decides: cut the time step, stop, ...), FATERR(IAM, MSG) (bad input; the run
 *      cannot proceed). CHARACTER*(*) arguments, so the C side calls logmes(msg, len) etc.
 *      The library returns to the host after calling any of them; a host routine may STOP
 *      (that is the host ending itself) but must not unwind through the library otherwise.
 *      Without registration, messages go to stderr prefixed "ver: ". VERDES turns an error
 *      code into its one-line description in a caller-provided CHARACTER buffer.
 *  A9  The host stores UI, GC, DC and EC (plain DOUBLE PRECISION arrays) and passes them
 *      back unchanged on every call; the library keeps no state of its own besides the three
 *      message routines of VERREG, and rebuilds its constants from UI and DC on every call
 *      (a copy of a few dozen numbers). A checksum (VER_DC_CHECKSUM) over UI and DC's
 *      private section detects UI or DC changed after UINCHK (VER_ERR_LAYOUT).
 *  A10 Threads: every routine is reentrant; calls on disjoint blocks (disjoint output arrays)
 *      may run concurrently on any number of threads and give bit-identical results to a
 *      serial run. VERREG must be called before concurrent calls start. The registered
 *      message routines may be called from any thread and must be thread-safe.
 *  A11 CHARACTER inputs are blank-padded (trailing blanks and NULs are ignored); material
 *      names are case-insensitive. CHARACTER outputs are blank-padded, never NUL-terminated.
 *  A12 The extra variables of the model occupy the first 15 (CE group) or 13 (EOS group)
 *      rows of the host's SV(NX,NBLK) / SVE(NXE,NBLK); NX and NXE are the leading dimensions
 *      the host passes (>= 15, >= 13). The host advects each of them as a cell quantity
 *      (IADVCT), except RHOO and ENT, and treats a 5-component deviator as 5 scalars.
 *  A13 Cycle: the Lagrangian update (VERDRV, from CTH's ELSG) gets the density at n+1, the
 *      mixture pressure at n from the host's last EOS call, the half-step strain rate and
 *      the extra variables at n; it returns the stress deviator at n+1 (the host forms
 *      sigma = s - p I with its own EOS pressure and updates e by all the work done, viscous
 *      and plastic included). After the remap (CTH's EREB) the host calls VERSWP (copy the
 *      13 thermodynamic CE values into the EOS group), its EOS call (EOSVEV), then VERSTO
 *      (store rho and S as RHOO and ENT for the next cycle).
 *  A14 Input order (CTH reads the EOS deck before the EP deck): EOSVEI (R0, T0, CV of the
 *      "mat2 ve ... R0= T0= CV=" line) and EOSVEK, then UINEP, the host's deck overrides of
 *      UI (e.g. "matep 2 VER SAND RHO = 0.4" sets UI(VER_UI_RHO)), UINCHK, UINISV. The deck
 *      value T0 is the gas reference density rho0g, not a temperature (SPEC errata).
 *
 * ---- Entry points ---------------------------------------------------------------------
 *  VERABI  sizes and version            VERREG  register LOGMES/BOMBED/FATERR
 *  VERDES  describe an error code       EOSVEI  EOS input R0, T0, CV -> EC
 *  EOSVEK  the 13 EOS extra variables   UINEP   VP_data row -> UI
 *  UINCHK  checks, GC and DC            UINISV  the 15 CE extra variables
 *  VERDRV  Lagrangian update (block)    VERSWP  CE -> EOS copy after the remap (block)
 *  VERSTO  post-EOS store (block)       EOSVEV  EOS, energy form (block)
 *  EOSVES  EOS, temperature form (block)
 */
#ifndef VER_ABI_H
#define VER_ABI_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Hidden length of a CHARACTER argument (gfortran >= 8, ifort: size_t by value). */
typedef size_t ver_strlen;

/* ---- Version and array sizes ------------------------------------------------------- */
enum {
  VER_ABI_VERSION = 1,
  VER_NUI = 33,    /* UI(VER_NUI): the 27 keys and the 6 optional keys */
  VER_NGC = 7,     /* GC(VER_NGC) */
  VER_NDC = 34,    /* DC(VER_NDC) */
  VER_NEC = 6,     /* EC(VER_NEC) */
  VER_NX_CE = 15,  /* CE extra variables (UINISV) */
  VER_NX_EOS = 13, /* EOS extra variables (EOSVEK) */
  VER_NRDIM = 7,   /* RDIM(7,NX) rows: length, mass, time, temperature, count, current,
                      luminosity */
  VER_NIT_ROWS = 3 /* NIT(3,NBLK) of VERDRV */
};

/* Value of GC(VER_GC_LAYOUT), DC(VER_DC_LAYOUT), EC(VER_EC_LAYOUT) once filled. */
#define VER_LAYOUT_TAG 100001.0 /* 100000 + VER_ABI_VERSION */

/* ---- UI(33): the VP_data row exactly as read, model input units (docs/vp_data.md) -----
 * 1..27 the report's keys; 28..33 the optional keys (model levels, solver controls) with
 * their defaults when the row does not give them. The host may overwrite any slot with a
 * deck value ("matep 2 VER SAND RHO = 0.4 HEATX = 1") before UINCHK, never after. */
enum {
  VER_UI_RHO = 1,    /* initial density rho0, g/cm3 */
  VER_UI_C0G = 2,    /* gas sound velocity c0, km/s */
  VER_UI_GAMG = 3,   /* gas polytropic exponent */
  VER_UI_RHOS = 4,   /* solid reference density rho0s, g/cm3 */
  VER_UI_C0S = 5,    /* solid bulk sound velocity a0, km/s */
  VER_UI_B0S = 6,    /* solid shear sound velocity b0, km/s */
  VER_UI_ALF = 7,    /* bulk modulus exponent alpha0 */
  VER_UI_BET = 8,    /* shear modulus exponent beta0 */
  VER_UI_GAMS = 9,   /* solid Grueneisen coefficient gamma0 */
  VER_UI_CVS = 10,   /* solid specific heat cvs, (km/s)^2/K */
  VER_UI_PRS0 = 11,  /* ambient pressure p0, GPa */
  VER_UI_LGEP1 = 12, /* log10 of the first yield strain rate in 1/s */
  VER_UI_LGEP2 = 13, /* log10 of the second yield strain rate in 1/s */
  VER_UI_Y1C = 14,   /* compressive yields at the two rates, GPa */
  VER_UI_Y2C = 15,
  VER_UI_Y1T = 16, /* tensile yields, GPa; Y1T < 0: tension = compression */
  VER_UI_Y2T = 17,
  VER_UI_AN2 = 18,      /* initial defect density N0 */
  VER_UI_AM2 = 19,      /* defect multiplication factor M */
  VER_UI_TET00 = 20,    /* theta00 of the compaction kinetic */
  VER_UI_PCR = 21,      /* pc, GPa */
  VER_UI_ANCR = 22,     /* nc */
  VER_UI_PSI00 = 23,    /* psi00, (10 us)/cm^2 */
  VER_UI_D0 = 24,       /* grain size d0, cm */
  VER_UI_AKG = 25,      /* gas conductivity k1, g cm/((10 us)^3 K) */
  VER_UI_AKS = 26,      /* solid conductivity k2, g cm/((10 us)^3 K) */
  VER_UI_AHTS = 27,     /* heat exchange coefficient A_S */
  VER_UI_STRENGTH = 28, /* strength of the solid: 1 on (default), 0 off */
  VER_UI_HEATX = 29,    /* heat exchange: 0 kinetic (default), 1 adiabatic, 2 equilibrium */
  VER_UI_COMPACT = 30,  /* compaction: 0 kinetic (default), 1 pressure equilibrium */
  VER_UI_YFIT = 31,     /* eq. 17 form: 0 as printed (default), 1 self-consistent */
  VER_UI_NTOL = 32,     /* tolerance of every Newton loop, (0, 1e-3], default 1e-13 */
  VER_UI_NMAXIT = 33    /* iteration cap of every Newton loop, [1, 1000], default 60 */
};

/* ---- GC(7): global constants, filled by UINCHK, host units -------------------------- */
enum {
  VER_GC_LAYOUT = 1,          /* VER_LAYOUT_TAG */
  VER_GC_P0 = 2,              /* ambient pressure p0, dyn/cm2 */
  VER_GC_T0 = 3,              /* reference temperature of both phases (293 K), eV */
  VER_GC_UNIT_LENGTH = 4,     /* size of the model unit in host units: cm per cm (1) */
  VER_GC_UNIT_MASS = 5,       /*   g per g (1) */
  VER_GC_UNIT_TIME = 6,       /*   s per 10 us (1e-5) */
  VER_GC_UNIT_TEMPERATURE = 7 /*   eV per K (1/11604.51812) */
};

/* ---- DC(34): derived constants, filled by UINCHK, read-only for the host -------------
 * Slots 1..20: for the host's information, host units. Slots 21..34: private (model units,
 * used by the physics routines). */
enum {
  VER_DC_LAYOUT = 1,     /* VER_LAYOUT_TAG */
  VER_DC_CHECKSUM = 2,   /* checksum of UI and DC(21:34), an integer below 2^48 */
  VER_DC_RHO0 = 3,       /* initial density rho0, g/cm3 */
  VER_DC_RHO0G = 4,      /* gas reference density g p0 / c0^2, g/cm3 */
  VER_DC_RHO0S = 5,      /* solid reference density, g/cm3 */
  VER_DC_CVG = 6,        /* gas specific heat c0^2 / (g (g-1) T0), erg/(g eV) */
  VER_DC_CVS = 7,        /* solid specific heat, erg/(g eV) */
  VER_DC_C_INIT = 8,     /* initial gas mass concentration c */
  VER_DC_THETA_INIT = 9, /* initial gas volume concentration theta */
  VER_DC_BULK = 10,      /* solid bulk modulus K = rho0s a0^2, dyn/cm2 */
  VER_DC_SHEAR = 11,     /* solid shear modulus G = rho0s b0^2, dyn/cm2 */
  VER_DC_POISSON = 12,   /* Poisson's ratio of the solid */
  VER_DC_EDOT1 = 13,     /* yield strain rates 10^LGEP1, 10^LGEP2, 1/s */
  VER_DC_EDOT2 = 14,
  VER_DC_TAU0_C = 15,   /* relaxation time tau0 (eq. 15, 17), compression, s */
  VER_DC_D0_C = 16,     /* D0 (eq. 15, 17), compression, dyn/cm2 */
  VER_DC_TAU0_T = 17,   /* tau0, tension, s */
  VER_DC_D0_T = 18,     /* D0, tension, dyn/cm2 */
  VER_DC_FIT_FORM = 19, /* eq. 17 form used: 0 as printed, 1 self-consistent */
  VER_DC_CS_INIT = 20,  /* frozen sound speed at the initial state, cm/s */
  VER_DC_PRIVATE = 21   /* first private slot; DC(21:34) */
};

/* ---- EC(6): EOS constants of the "mat2 ve" deck line, filled by EOSVEI -------------- */
enum {
  VER_EC_LAYOUT = 1,     /* VER_LAYOUT_TAG */
  VER_EC_R0 = 2,         /* deck R0 = rho0, g/cm3 */
  VER_EC_T0 = 3,         /* deck T0 = rho0g, g/cm3 (a density despite its name) */
  VER_EC_CV = 4,         /* deck CV = rho0s, g/cm3 */
  VER_EC_THETA_INIT = 5, /* theta = (CV - R0) / (CV - T0) */
  VER_EC_C_INIT = 6      /* c = theta T0 / R0 */
};

/* ---- Extra variables (SPEC section 4) --------------------------------------------------
 * CE group, SV(1:15, i), host units:                                         IADVCT ITYPE
 *   1-5   E11 E22 E12 E23 E31  specific strain deviator e_ij, cm3/g             0    5,-5
 *   6     CMS                  gas mass concentration c                         0    1
 *   7     TET                  gas volume concentration theta                   1    1
 *   8     XI                   entropy disequilibrium chi, erg/(g eV)           0    1
 *   9-13  LM11 .. LM31         strain imbalance lambda_ij, cm3/g                0    5,-5
 *   14    RHOO                 density at the start of the cycle, g/cm3         2    1
 *   15    ENT                  mixture entropy S at the start of the cycle,     2    1
 *                              erg/(g eV)
 * EOS group, SVE(1:13, i): ER11..ER31, CRMS, RTET, XIR, LMR11..LMR31 = a copy of CE 1..13
 * (same units, advection and types), refreshed by VERSWP after every remap. */
enum {
  VER_CE_E11 = 1,
  VER_CE_E22 = 2,
  VER_CE_E12 = 3,
  VER_CE_E23 = 4,
  VER_CE_E31 = 5,
  VER_CE_CMS = 6,
  VER_CE_TET = 7,
  VER_CE_XI = 8,
  VER_CE_LM11 = 9,
  VER_CE_LM22 = 10,
  VER_CE_LM12 = 11,
  VER_CE_LM23 = 12,
  VER_CE_LM31 = 13,
  VER_CE_RHOO = 14,
  VER_CE_ENT = 15
};
enum {
  VER_EOS_ER11 = 1,
  VER_EOS_ER22 = 2,
  VER_EOS_ER12 = 3,
  VER_EOS_ER23 = 4,
  VER_EOS_ER31 = 5,
  VER_EOS_CRMS = 6,
  VER_EOS_RTET = 7,
  VER_EOS_XIR = 8,
  VER_EOS_LMR11 = 9,
  VER_EOS_LMR22 = 10,
  VER_EOS_LMR12 = 11,
  VER_EOS_LMR23 = 12,
  VER_EOS_LMR31 = 13
};

/* Component orders. */
enum { VER_T6_11 = 1, VER_T6_22 = 2, VER_T6_33 = 3, VER_T6_12 = 4, VER_T6_23 = 5, VER_T6_31 = 6 };
enum { VER_D5_11 = 1, VER_D5_22 = 2, VER_D5_12 = 3, VER_D5_23 = 4, VER_D5_31 = 5 };

/* IADVCT and ITYPE codes (MIG; 5 / -5 is this library's code for a 5-component deviator). */
enum { VER_ADVECT_MASS = 0, VER_ADVECT_VOLUME = 1, VER_ADVECT_NONE = 2 };
enum {
  VER_ITYPE_SCALAR = 1,
  VER_ITYPE_SYM6_FIRST = 6,
  VER_ITYPE_SYM6_NEXT = -6, /* MIG: symmetric tensor (not used) */
  VER_ITYPE_DEV5_FIRST = 5,
  VER_ITYPE_DEV5_NEXT = -5 /* deviator 11, 22, 12, 23, 31 */
};

/* Rows of NIT(3,NBLK) of VERDRV: Newton iterations of each part of the update. */
enum { VER_NIT_COMPACTION = 1, VER_NIT_HEAT = 2, VER_NIT_STRENGTH = 3 };

/* ---- Error codes (IERR) ------------------------------------------------------------ */
enum {
  VER_OK = 0,
  VER_ERR_ARGUMENT = 1,         /* bad scalar argument: NBLK <= 0, NX too small, DT < 0 or
                                   not finite, a null pointer, an absurd CHARACTER length */
  VER_ERR_INPUT = 2,            /* VP_data unreadable or invalid, or UI fails the checks */
  VER_ERR_UNKNOWN_MATERIAL = 3, /* the material name is not in the VP_data file */
  VER_ERR_DECK_MISMATCH = 4,    /* deck R0/T0/CV differ from RHO/rho0g/RHOS by > 1e-6 rel. */
  VER_ERR_LAYOUT = 5,           /* GC/DC/EC not filled by UINCHK/EOSVEI, or UI/DC changed */
  VER_ERR_BUFFER = 6,           /* a CHARACTER output is too short */
  VER_ERR_STATE = 7,            /* a cell's state is invalid (NaN, rho <= 0, c or theta
                                   outside (0, 1), T <= 0) */
  VER_ERR_EOS_RANGE = 8,        /* a cell's state is outside the EOS (energy below the cold
                                   curve, no state at n+1) */
  VER_ERR_NO_CONVERGENCE = 9,   /* an iteration reached its cap */
  VER_ERR_NONFINITE = 10,       /* a result was not finite (nothing written) */
  VER_ERR_INTERNAL = 99         /* unexpected internal failure (e.g. out of memory) */
};

/* ---- Per-cell status IST(NBLK) of the block routines --------------------------------
 * EOSVEV / EOSVES: 0 ok, 1 bad input (NaN, rho <= 0, T <= 0), 2 c or theta outside (0, 1),
 *   3 energy below the cold curve, 4 no convergence, 5 imaginary sound speed (a WARNING:
 *   (dp/drho)_S <= 0 in deep tension; every output is written, CS = 0, IERR is not set),
 *   7 a phase temperature or derivative outside the range of a double, 90 non-finite
 *   result.
 * VERDRV: 0 ok, 1 bad input, 2 the state at n+1 could not be evaluated, 3 no convergence,
 *   90 non-finite result.
 * VERSWP / VERSTO: 0 ok, 1 bad input.
 * A failed cell (status other than 0 and 5) gets nothing written into its output arrays;
 * the other cells of the block are computed; IERR is the code of the first failed cell and
 * one BOMBED message names that cell, its values and the number of failed cells. */
enum { VER_CELL_OK = 0, VER_CELL_BAD_INPUT = 1, VER_CELL_NONFINITE = 90 };
enum { /* EOSVEV, EOSVES */
       VER_EOS_CELL_FRACTION = 2,
       VER_EOS_CELL_COLD_CURVE = 3,
       VER_EOS_CELL_NO_CONVERGENCE = 4,
       VER_EOS_CELL_IMAGINARY_CS = 5,
       VER_EOS_CELL_OUT_OF_RANGE = 7
};
enum { /* VERDRV */
       VER_DRV_CELL_EOS_FAILURE = 2,
       VER_DRV_CELL_NO_CONVERGENCE = 3
};

/* ---- Message routines (A8) ---------------------------------------------------------- */
typedef void (*ver_logmes_fn)(const char* msg, ver_strlen msg_len);
typedef void (*ver_bombed_fn)(const char* msg, ver_strlen msg_len);
typedef void (*ver_faterr_fn)(const char* iam, const char* msg, ver_strlen iam_len,
                              ver_strlen msg_len);

/* ---- Entry points --------------------------------------------------------------------- */

/* VERABI(VERSION, NUI, NGC, NDC, NEC, NXCE, NXEOS, IERR): the values of VER_ABI_VERSION,
 * VER_NUI, VER_NGC, VER_NDC, VER_NEC, VER_NX_CE, VER_NX_EOS compiled into the library. */
void verabi_(int* version, int* nui, int* ngc, int* ndc, int* nec, int* nxce, int* nxeos,
             int* ierr);

/* VERREG(LOGMES, BOMBED, FATERR, IERR): registers the host's message routines (A8). A C
 * caller may pass NULL for any of them: that one goes back to stderr. Call it before any
 * concurrent call (A10). */
void verreg_(ver_logmes_fn logmes, ver_bombed_fn bombed, ver_faterr_fn faterr, int* ierr);

/* VERDES(CODE, TEXT, IERR): the one-line description of error code CODE, blank-padded into
 * TEXT (truncated to LEN(TEXT); 80 characters are enough). IERR = VER_ERR_ARGUMENT for an
 * unknown code (TEXT then says so). */
void verdes_(const int* code, char* text, int* ierr, ver_strlen text_len);

/* EOSVEI(R0, T0, CV, EC, IERR): the EOS input of "mat2 ve pmma R0=0.4 T0=0.00121107266
 * CV=2.65": R0 = rho0, T0 = rho0g, CV = rho0s, all g/cm3, with 0 < T0 < R0 < CV. Fills
 * EC(VER_NEC) including the initial theta and c of the EOS group. UINCHK later compares R0,
 * T0, CV with the VP_data row and, when they agree, replaces EC's values by the row's. */
void eosvei_(const double* r0, const double* t0, const double* cv, double* ec, int* ierr);

/* EOSVEK(EC, NX, NAMEA, KEYA, RINIT, RDIM, IADVCT, ITYPE, IERR): the 13 EOS extra
 * variables (table above). NX = 13 on return; RINIT(13), RDIM(7,13), IADVCT(13), ITYPE(13)
 * must have room for 13; NAMEA and KEYA receive the names and plot keys joined by '|',
 * blank-padded (VER_ERR_BUFFER, nothing written, when too short: 400 and 80 characters are
 * enough). Initial values: ER = LMR = XIR = 0, CRMS = EC(VER_EC_C_INIT),
 * RTET = EC(VER_EC_THETA_INIT). */
void eosvek_(const double* ec, int* nx, char* namea, char* keya, double* rinit, double* rdim,
             int* iadvct, int* itype, int* ierr, ver_strlen namea_len, ver_strlen keya_len);

/* UINEP(FILE, NAME, UI, IERR): reads the VP_data file FILE (a path) and copies the row of
 * material NAME (case-insensitive) into UI(33), in model input units, exactly as read. The
 * file must be valid as a whole (docs/vp_data.md). Errors: VER_ERR_INPUT (unreadable or
 * invalid file; FATERR names file, line, key and allowed range), VER_ERR_UNKNOWN_MATERIAL
 * (FATERR lists the names in the file). UI is unchanged on error. */
void uinep_(const char* file, const char* name, double* ui, int* ierr, ver_strlen file_len,
            ver_strlen name_len);

/* UINCHK(UI, GC, DC, EC, IERR): checks UI (every key's range and the rules between keys;
 * a message names the key, its value and the allowed range), derives the constants (gas
 * reference state, initial c and theta, moduli, eq. 17 fits), compares the deck values
 * EC(R0, T0, CV) with RHO, rho0g and RHOS (VER_ERR_DECK_MISMATCH when any relative
 * difference exceeds 1e-6; the message names both values), and fills GC(VER_NGC),
 * DC(VER_NDC) and refreshes EC from the row. LOGMES gets a summary line. Nothing is written
 * on error. */
void uinchk_(const double* ui, double* gc, double* dc, double* ec, int* ierr);

/* UINISV(UI, GC, DC, NX, NAMEA, KEYA, RINIT, RDIM, IADVCT, ITYPE, IERR): the 15 CE extra
 * variables (table above); as EOSVEK, with room for 15 (NAMEA: 500 characters are enough,
 * KEYA: 100). Initial values: E = LM = XI = ENT = 0, CMS = c, TET = theta (both phases at
 * their reference densities), RHOO = rho0. */
void uinisv_(const double* ui, const double* gc, const double* dc, int* nx, char* namea, char* keya,
             double* rinit, double* rdim, int* iadvct, int* itype, int* ierr, ver_strlen namea_len,
             ver_strlen keya_len);

/* VERDRV(NBLK, NX, DT, UI, GC, DC, RHO, P, D, SIG, SV, USM, IST, NIT, IERR): the Lagrangian
 * constitutive update of NBLK cells (SPEC section 3; report VERDRV/VERSIG/VEREXD/VERRLX).
 *   NBLK          in   number of cells, > 0
 *   NX            in   leading dimension of SV, >= 15
 *   DT            in   time step, s, >= 0
 *   UI, GC, DC    in   as filled by UINEP / UINCHK
 *   RHO(NBLK)     in   density at n+1, g/cm3
 *   P(NBLK)       in   mixture pressure at n, dyn/cm2 (selects the tensile constants when
 *                      negative and sets theta0(p) of the compaction kinetic)
 *   D(6,NBLK)     in   half-step symmetric velocity gradient, 1/s, order VER_T6_*
 *   SIG(6,NBLK)   out  stress deviator s_ij at n+1, dyn/cm2, positive in tension, order
 *                      VER_T6_* (the input values are not used: the state at n is in SV)
 *   SV(NX,NBLK)   in/out CE extra variables 1..13 at n -> n+1 (RHOO, ENT are read only)
 *   USM(NBLK)     out  uniaxial-strain modulus rho c_L^2 at n+1, dyn/cm2 (time step)
 *   IST(NBLK)     out  per-cell status (table above)
 *   NIT(3,NBLK)   out  Newton iterations: compaction, heat exchange, strength (VER_NIT_*)
 * A failed cell keeps its SIG, SV and USM untouched. */
void verdrv_(const int* nblk, const int* nx, const double* dt, const double* ui, const double* gc,
             const double* dc, const double* rho, const double* p, const double* d, double* sig,
             double* sv, double* usm, int* ist, int* nit, int* ierr);

/* VERSWP(NBLK, NX, SV, NXE, SVE, IERR): after the remap, SVE(1:13, i) = SV(1:13, i)
 * (the report's VERSWP). A cell with a non-finite value is not copied (IERR = VER_ERR_STATE,
 * BOMBED names the cell and the variable); the other cells are. */
void verswp_(const int* nblk, const int* nx, const double* sv, const int* nxe, double* sve,
             int* ierr);

/* VERSTO(NBLK, NX, RHO, S, SV, IERR): after the EOS call of the remap step,
 * SV(VER_CE_RHOO, i) = RHO(i) and SV(VER_CE_ENT, i) = S(i) (g/cm3, erg/(g eV)), the state
 * at the start of the next cycle. A cell with RHO <= 0 or a non-finite value is not stored
 * (IERR = VER_ERR_STATE, BOMBED names it). */
void versto_(const int* nblk, const int* nx, const double* rho, const double* s, double* sv,
             int* ierr);

/* EOSVEV(NBLK, UI, GC, DC, NXE, SVE, RHO, E, P, T, CS, DPDR, DPDT, DEDR, DEDT, S, IST,
 *        NIT, IERR): the mixture EOS in energy form on NBLK cells.
 *   NXE           in   leading dimension of SVE, >= 13
 *   SVE(NXE,NBLK) in   the 13 EOS extra variables
 *   RHO(NBLK)     in   density, g/cm3
 *   E(NBLK)       in   specific internal energy, erg/g (0 at the reference state)
 *   P(NBLK)       out  pressure, dyn/cm2
 *   T(NBLK)       out  temperature (T1 + T2)/2, eV
 *   CS(NBLK)      out  frozen sound speed sqrt((dp/drho)_S), cm/s (0 when imaginary)
 *   DPDR(NBLK)    out  (dp/drho)_T, (cm/s)^2
 *   DPDT(NBLK)    out  (dp/dT)_rho, dyn/cm2/eV
 *   DEDR(NBLK)    out  (de/drho)_T, erg/g per g/cm3
 *   DEDT(NBLK)    out  (de/dT)_rho, erg/(g eV)
 *   S(NBLK)       out  specific entropy, erg/(g eV) (for VERSTO; pass scratch if unused)
 *   IST(NBLK)     out  per-cell status;  NIT(NBLK) out  Newton iterations of the S solve */
void eosvev_(const int* nblk, const double* ui, const double* gc, const double* dc, const int* nxe,
             const double* sve, const double* rho, const double* e, double* p, double* t,
             double* cs, double* dpdr, double* dpdt, double* dedr, double* dedt, double* s,
             int* ist, int* nit, int* ierr);

/* EOSVES(NBLK, UI, GC, DC, NXE, SVE, RHO, T, P, E, CS, DPDR, DPDT, DEDR, DEDT, S, IST,
 *        NIT, IERR): the temperature form: T(NBLK) in (eV), E(NBLK) out (erg/g); the other
 * arguments as EOSVEV. */
void eosves_(const int* nblk, const double* ui, const double* gc, const double* dc, const int* nxe,
             const double* sve, const double* rho, const double* t, double* p, double* e,
             double* cs, double* dpdr, double* dpdt, double* dedr, double* dedt, double* s,
             int* ist, int* nit, int* ierr);

#ifdef __cplusplus
}
#endif

#endif /* VER_ABI_H */
