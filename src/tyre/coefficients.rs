//! Magic Formula coefficients of a property file, in SI, with the defaults
//! used when a key is absent.
//!
//! Defaults are mfeval's (its `readTIR` gives every parameter a file omits
//! a value; the figures are those of the MF-Tyre/MF-Swift 6.1 example
//! parameter set): e.g. `RBX1 = 20`, `RBX2 = 15`, `RCX1 = 1`, `RBY1 = 10`,
//! `RBY2 = 10`, `RCY1 = 1`, `RVY4 = 20`, `QSY1 = 0.01`, `QSY7 = 0.85`,
//! `FZMIN = 100 N`, `FZMAX = 10 kN`, `CAMMIN/CAMMAX = -/+0.175 rad`, every
//! scale factor `L*` 1 (`LMUV` 0: mfeval does not model friction decay with
//! slip speed), the rest 0. The model lists every coefficient it defaulted
//! (one warning per file, [`super::model`]), so nothing is silently zero.
//!
//! Not defaulted: the required keys (checked in [`super::model`]), the
//! informative dimensions (`WIDTH`, `ASPECT_RATIO`, `RIM_RADIUS`, `RIM_WIDTH`,
//! unused by the evaluator) and `INFLPRES` (absent, it is `NOMPRES`). For an
//! MF 5.2 file the MF 6.x-only keys ([`MF6_ONLY_KEYS`]) are not part of its
//! format: they are not listed, and those that would change an MF 5.2
//! result keep a neutral value ([`MF52_NEUTRAL`]).

use super::tir_units::KeyDimension;

macro_rules! coefficients {
    ($( $key:literal => $field:ident : $default:expr, $dim:ident, $doc:literal; )*) => {
        /// Coefficients of the steady-state Magic Formula, named as the
        /// property-file keys in lower case. SI units; dimensionless unless
        /// the field says otherwise.
        #[derive(Debug, Clone, PartialEq, serde::Serialize)]
        pub struct Coefficients {
            $( #[doc = $doc] pub $field: f64, )*
        }

        impl Default for Coefficients {
            fn default() -> Self {
                Coefficients { $( $field: $default, )* }
            }
        }

        impl Coefficients {
            /// Keys this struct holds, with their dimension.
            pub const KEYS: &'static [(&'static str, KeyDimension)] = &[ $( ($key, KeyDimension::$dim), )* ];

            /// Set the coefficient named `key` (upper case, SI value); false if unknown.
            pub fn set(&mut self, key: &str, value: f64) -> bool {
                match key {
                    $( $key => { self.$field = value; true } )*
                    _ => false,
                }
            }

            /// The coefficient named `key` (upper case), if this struct holds it.
            pub fn get(&self, key: &str) -> Option<f64> {
                match key {
                    $( $key => Some(self.$field), )*
                    _ => None,
                }
            }
        }
    };
}

coefficients! {
    "LONGVL" => longvl: 0.0, Velocity, "Measurement speed [m/s]";
    "VXLOW" => vxlow: 1.0, Velocity, "Lower boundary of slip calculation [m/s]";
    "UNLOADED_RADIUS" => unloaded_radius: 0.0, Length, "Free tyre radius - NEVER MODIFY THIS PARAMETER [m]";
    "WIDTH" => width: 0.0, Length, "Nominal section width of the tyre [m]";
    "ASPECT_RATIO" => aspect_ratio: 0.0, Ratio, "Nominal aspect ratio [-]";
    "RIM_RADIUS" => rim_radius: 0.0, Length, "Nominal rim radius [m]";
    "RIM_WIDTH" => rim_width: 0.0, Length, "Rim width [m]";
    "INFLPRES" => inflpres: 0.0, Pressure, "Tyre inflation pressure - Modify this parameter to change inflation pressure [Pa]";
    "NOMPRES" => nompres: 0.0, Pressure, "Nominal tyre inflation pressure - NEVER MODIFY THIS PARAMETER [Pa]";
    "FNOMIN" => fnomin: 0.0, Force, "Nominal wheel load [N]";
    "VERTICAL_STIFFNESS" => vertical_stiffness: 0.0, Stiffness, "Tyre vertical stiffness [N/m]";
    "VERTICAL_DAMPING" => vertical_damping: 50.0, Damping, "Tyre vertical damping [N s/m]";
    "BREFF" => breff: 8.4, Ratio, "Low load stiffness effective rolling radius [-]";
    "DREFF" => dreff: 0.27, Ratio, "Peak value of effective rolling radius [-]";
    "FREFF" => freff: 0.07, Ratio, "High load stiffness effective rolling radius [-]";
    "Q_RE0" => q_re0: 1.0, Ratio, "Ratio of free tyre radius with nominal tyre radius [-]";
    "Q_V1" => q_v1: 0.0, Ratio, "Tyre radius increase with speed [-]";
    "Q_V2" => q_v2: 0.0, Ratio, "Vertical stiffness increase with speed [-]";
    "Q_FZ2" => q_fz2: 1e-4, Ratio, "Quadratic term in load vs. deflection [-]";
    "Q_FCX" => q_fcx: 0.0, Ratio, "Longitudinal force influence on vertical stiffness [-]";
    "Q_FCY" => q_fcy: 0.0, Ratio, "Lateral force influence on vertical stiffness [-]";
    "PFZ1" => pfz1: 0.0, Ratio, "Pressure effect on vertical stiffness [-]";
    "BOTTOM_OFFST" => bottom_offst: 0.01, Length, "Distance to rim when bottoming starts to occur [m]";
    "BOTTOM_STIFF" => bottom_stiff: 2e6, Stiffness, "Vertical stiffness of bottomed tyre [N/m]";
    "PRESMIN" => presmin: 1e4, Pressure, "Minimum valid tyre inflation pressure [Pa]";
    "PRESMAX" => presmax: 1e6, Pressure, "Maximum valid tyre inflation pressure [Pa]";
    "FZMIN" => fzmin: 100.0, Force, "Minimum allowed wheel load [N]";
    "FZMAX" => fzmax: 10_000.0, Force, "Maximum allowed wheel load [N]";
    "KPUMIN" => kpumin: -1.5, Ratio, "Minimum valid wheel slip [-]";
    "KPUMAX" => kpumax: 1.5, Ratio, "Maximum valid wheel slip [-]";
    "ALPMIN" => alpmin: -1.5, Angle, "Minimum valid slip angle [rad]";
    "ALPMAX" => alpmax: 1.5, Angle, "Maximum valid slip angle [rad]";
    "CAMMIN" => cammin: -0.175, Angle, "Minimum valid camber angle [rad]";
    "CAMMAX" => cammax: 0.175, Angle, "Maximum valid camber angle [rad]";
    "LFZO" => lfzo: 1.0, Ratio, "Scale factor of nominal (rated) load [-]";
    "LCX" => lcx: 1.0, Ratio, "Scale factor of Fx shape factor [-]";
    "LMUX" => lmux: 1.0, Ratio, "Scale factor of Fx peak friction coefficient [-]";
    "LEX" => lex: 1.0, Ratio, "Scale factor of Fx curvature factor [-]";
    "LKX" => lkx: 1.0, Ratio, "Scale factor of Fx slip stiffness [-]";
    "LHX" => lhx: 1.0, Ratio, "Scale factor of Fx horizontal shift [-]";
    "LVX" => lvx: 1.0, Ratio, "Scale factor of Fx vertical shift [-]";
    "LCY" => lcy: 1.0, Ratio, "Scale factor of Fy shape factor [-]";
    "LMUY" => lmuy: 1.0, Ratio, "Scale factor of Fy peak friction coefficient [-]";
    "LEY" => ley: 1.0, Ratio, "Scale factor of Fy curvature factor [-]";
    "LKY" => lky: 1.0, Ratio, "Scale factor of Fy cornering stiffness [-]";
    "LHY" => lhy: 1.0, Ratio, "Scale factor of Fy horizontal shift [-]";
    "LVY" => lvy: 1.0, Ratio, "Scale factor of Fy vertical shift [-]";
    "LTR" => ltr: 1.0, Ratio, "Scale factor of peak of pneumatic trail [-]";
    "LRES" => lres: 1.0, Ratio, "Scale factor for offset of residual torque [-]";
    "LXAL" => lxal: 1.0, Ratio, "Scale factor of alpha influence on Fx [-]";
    "LYKA" => lyka: 1.0, Ratio, "Scale factor of kappa influence on Fy [-]";
    "LVYKA" => lvyka: 1.0, Ratio, "Scale factor of kappa induced Fy [-]";
    "LS" => ls: 1.0, Ratio, "Scale factor of moment arm of Fx [-]";
    "LKYC" => lkyc: 1.0, Ratio, "Scale factor of camber force stiffness [-]";
    "LKZC" => lkzc: 1.0, Ratio, "Scale factor of camber torque stiffness [-]";
    "LVMX" => lvmx: 1.0, Ratio, "Scale factor of Mx vertical shift [-]";
    "LMX" => lmx: 1.0, Ratio, "Scale factor of overturning couple [-]";
    "LMY" => lmy: 1.0, Ratio, "Scale factor of rolling resistance torque [-]";
    "LMUV" => lmuv: 0.0, Ratio, "Scale factor of friction decay with slip speed [-]";
    "PCX1" => pcx1: 1.65, Ratio, "Shape factor Cfx for longitudinal force [-]";
    "PDX1" => pdx1: 1.3, Ratio, "Longitudinal friction Mux at Fznom [-]";
    "PDX2" => pdx2: -0.15, Ratio, "Variation of friction Mux with load [-]";
    "PDX3" => pdx3: 0.0, Ratio, "Variation of friction Mux with camber squared [-]";
    "PEX1" => pex1: 0.0, Ratio, "Longitudinal curvature Efx at Fznom [-]";
    "PEX2" => pex2: 0.0, Ratio, "Variation of curvature Efx with load [-]";
    "PEX3" => pex3: 0.0, Ratio, "Variation of curvature Efx with load squared [-]";
    "PEX4" => pex4: 0.0, Ratio, "Factor in curvature Efx while driving [-]";
    "PKX1" => pkx1: 20.0, Ratio, "Longitudinal slip stiffness Kfx/Fz at Fznom [-]";
    "PKX2" => pkx2: 0.0, Ratio, "Variation of slip stiffness Kfx/Fz with load [-]";
    "PKX3" => pkx3: 0.0, Ratio, "Exponent in slip stiffness Kfx/Fz with load [-]";
    "PHX1" => phx1: 0.0, Ratio, "Horizontal shift Shx at Fznom [-]";
    "PHX2" => phx2: 0.0, Ratio, "Variation of shift Shx with load [-]";
    "PVX1" => pvx1: 0.0, Ratio, "Vertical shift Svx/Fz at Fznom [-]";
    "PVX2" => pvx2: 0.0, Ratio, "Variation of shift Svx/Fz with load [-]";
    "PPX1" => ppx1: 0.0, Ratio, "linear influence of inflation pressure on longitudinal slip stiffness [-]";
    "PPX2" => ppx2: 0.0, Ratio, "quadratic influence of inflation pressure on longitudinal slip stiffness [-]";
    "PPX3" => ppx3: 0.0, Ratio, "linear influence of inflation pressure on peak longitudinal friction [-]";
    "PPX4" => ppx4: 0.0, Ratio, "quadratic influence of inflation pressure on peak longitudinal friction [-]";
    "RBX1" => rbx1: 20.0, Ratio, "Slope factor for combined slip Fx reduction [-]";
    "RBX2" => rbx2: 15.0, Ratio, "Variation of slope Fx reduction with kappa [-]";
    "RBX3" => rbx3: 0.0, Ratio, "Influence of camber on stiffness for Fx combined [-]";
    "RCX1" => rcx1: 1.0, Ratio, "Shape factor for combined slip Fx reduction [-]";
    "REX1" => rex1: 0.0, Ratio, "Curvature factor of combined Fx [-]";
    "REX2" => rex2: 0.0, Ratio, "Curvature factor of combined Fx with load [-]";
    "RHX1" => rhx1: 0.0, Ratio, "Shift factor for combined slip Fx reduction [-]";
    "QSX1" => qsx1: 0.0, Ratio, "Lateral force induced overturning moment [-]";
    "QSX2" => qsx2: 0.0, Ratio, "Camber induced overturning couple [-]";
    "QSX3" => qsx3: 0.0, Ratio, "Fy induced overturning couple [-]";
    "QSX4" => qsx4: 5.0, Ratio, "Mixed load lateral force and camber on Mx [-]";
    "QSX5" => qsx5: 1.0, Ratio, "Load effect on Mx with lateral force and camber [-]";
    "QSX6" => qsx6: 10.0, Ratio, "B-factor of load with Mx [-]";
    "QSX7" => qsx7: 0.0, Ratio, "Camber with load on Mx [-]";
    "QSX8" => qsx8: 0.0, Ratio, "Lateral force with load on Mx [-]";
    "QSX9" => qsx9: 0.4, Ratio, "B-factor of lateral force with load on Mx [-]";
    "QSX10" => qsx10: 0.0, Ratio, "Vertical force with camber on Mx [-]";
    "QSX11" => qsx11: 5.0, Ratio, "B-factor of vertical force with camber on Mx [-]";
    "QSX12" => qsx12: 0.0, Ratio, "Camber squared induced overturning moment [-]";
    "QSX13" => qsx13: 0.0, Ratio, "Lateral force induced overturning moment [-]";
    "QSX14" => qsx14: 0.0, Ratio, "Lateral force induced overturning moment with camber [-]";
    "PPMX1" => ppmx1: 0.0, Ratio, "Influence of inflation pressure on overturning moment [-]";
    "PCY1" => pcy1: 1.3, Ratio, "Shape factor Cfy for lateral forces [-]";
    "PDY1" => pdy1: 1.1, Ratio, "Lateral friction Muy [-]";
    "PDY2" => pdy2: -0.15, Ratio, "Variation of friction Muy with load [-]";
    "PDY3" => pdy3: 0.0, Ratio, "Variation of friction Muy with squared camber [-]";
    "PEY1" => pey1: 0.0, Ratio, "Lateral curvature Efy at Fznom [-]";
    "PEY2" => pey2: 0.0, Ratio, "Variation of curvature Efy with load [-]";
    "PEY3" => pey3: 0.0, Ratio, "Zero order camber dependency of curvature Efy [-]";
    "PEY4" => pey4: 0.0, Ratio, "Variation of curvature Efy with camber [-]";
    "PEY5" => pey5: 0.0, Ratio, "Variation of curvature Efy with camber squared [-]";
    "PKY1" => pky1: -20.0, Ratio, "Maximum value of stiffness Kfy/Fznom [-]";
    "PKY2" => pky2: 1.0, Ratio, "Load at which Kfy reaches maximum value [-]";
    "PKY3" => pky3: 0.0, Ratio, "Variation of Kfy/Fznom with camber [-]";
    "PKY4" => pky4: 2.0, Ratio, "Curvature of stiffness Kfy [-]";
    "PKY5" => pky5: 0.0, Ratio, "Peak stiffness variation with camber squared [-]";
    "PKY6" => pky6: -1.0, Ratio, "Fy camber stiffness factor [-]";
    "PKY7" => pky7: 0.0, Ratio, "Vertical load dependency of camber stiffness [-]";
    "PHY1" => phy1: 0.0, Ratio, "Horizontal shift Shy at Fznom [-]";
    "PHY2" => phy2: 0.0, Ratio, "Variation of shift Shy with load [-]";
    "PHY3" => phy3: 0.0, Ratio, "Variation of shift Shy with camber (MF 5.2) [-]";
    "PVY1" => pvy1: 0.0, Ratio, "Vertical shift in Svy/Fz at Fznom [-]";
    "PVY2" => pvy2: 0.0, Ratio, "Variation of shift Svy/Fz with load [-]";
    "PVY3" => pvy3: 0.0, Ratio, "Variation of shift Svy/Fz with camber [-]";
    "PVY4" => pvy4: 0.0, Ratio, "Variation of shift Svy/Fz with camber and load [-]";
    "PPY1" => ppy1: 0.0, Ratio, "influence of inflation pressure on cornering stiffness [-]";
    "PPY2" => ppy2: 0.0, Ratio, "influence of inflation pressure on dependency of nominal tyre load on cornering stiffness [-]";
    "PPY3" => ppy3: 0.0, Ratio, "linear influence of inflation pressure on lateral peak friction [-]";
    "PPY4" => ppy4: 0.0, Ratio, "quadratic influence of inflation pressure on lateral peak friction [-]";
    "PPY5" => ppy5: 0.0, Ratio, "Influence of inflation pressure on camber stiffness [-]";
    "RBY1" => rby1: 10.0, Ratio, "Slope factor for combined Fy reduction [-]";
    "RBY2" => rby2: 10.0, Ratio, "Variation of slope Fy reduction with alpha [-]";
    "RBY3" => rby3: 0.0, Ratio, "Shift term for alpha in slope Fy reduction [-]";
    "RBY4" => rby4: 0.0, Ratio, "Influence of camber on stiffness of Fy combined [-]";
    "RCY1" => rcy1: 1.0, Ratio, "Shape factor for combined Fy reduction [-]";
    "REY1" => rey1: 0.0, Ratio, "Curvature factor of combined Fy [-]";
    "REY2" => rey2: 0.0, Ratio, "Curvature factor of combined Fy with load [-]";
    "RHY1" => rhy1: 0.0, Ratio, "Shift factor for combined Fy reduction [-]";
    "RHY2" => rhy2: 0.0, Ratio, "Shift factor for combined Fy reduction with load [-]";
    "RVY1" => rvy1: 0.0, Ratio, "Kappa induced side force Svyk/Muy*Fz at Fznom [-]";
    "RVY2" => rvy2: 0.0, Ratio, "Variation of Svyk/Muy*Fz with load [-]";
    "RVY3" => rvy3: 0.0, Ratio, "Variation of Svyk/Muy*Fz with camber [-]";
    "RVY4" => rvy4: 20.0, Ratio, "Variation of Svyk/Muy*Fz with alpha [-]";
    "RVY5" => rvy5: 2.0, Ratio, "Variation of Svyk/Muy*Fz with kappa [-]";
    "RVY6" => rvy6: 10.0, Ratio, "Variation of Svyk/Muy*Fz with atan(kappa) [-]";
    "QSY1" => qsy1: 0.01, Ratio, "Rolling resistance torque coefficient [-]";
    "QSY2" => qsy2: 0.0, Ratio, "Rolling resistance torque depending on Fx [-]";
    "QSY3" => qsy3: 4e-4, Ratio, "Rolling resistance torque depending on speed [-]";
    "QSY4" => qsy4: 4e-5, Ratio, "Rolling resistance torque depending on speed ^4 [-]";
    "QSY5" => qsy5: 0.0, Ratio, "Rolling resistance torque depending on camber squared [-]";
    "QSY6" => qsy6: 0.0, Ratio, "Rolling resistance torque depending on load and camber squared [-]";
    "QSY7" => qsy7: 0.85, Ratio, "Rolling resistance torque coefficient load dependency [-]";
    "QSY8" => qsy8: -0.4, Ratio, "Rolling resistance torque coefficient pressure dependency [-]";
    "QBZ1" => qbz1: 10.0, Ratio, "Trail slope factor for trail Bpt at Fznom [-]";
    "QBZ2" => qbz2: 0.0, Ratio, "Variation of slope Bpt with load [-]";
    "QBZ3" => qbz3: 0.0, Ratio, "Variation of slope Bpt with load squared [-]";
    "QBZ4" => qbz4: 0.0, Ratio, "Variation of slope Bpt with camber [-]";
    "QBZ5" => qbz5: 0.0, Ratio, "Variation of slope Bpt with absolute camber [-]";
    "QBZ9" => qbz9: 10.0, Ratio, "Factor for scaling factors of slope factor Br of Mzr [-]";
    "QBZ10" => qbz10: 0.0, Ratio, "Factor for dimensionless cornering stiffness of Br of Mzr [-]";
    "QCZ1" => qcz1: 1.1, Ratio, "Shape factor Cpt for pneumatic trail [-]";
    "QDZ1" => qdz1: 0.12, Ratio, "Peak trail Dpt' = Dpt*(Fz/Fznom*R0) [-]";
    "QDZ2" => qdz2: 0.0, Ratio, "Variation of peak Dpt' with load [-]";
    "QDZ3" => qdz3: 0.0, Ratio, "Variation of peak Dpt' with camber [-]";
    "QDZ4" => qdz4: 0.0, Ratio, "Variation of peak Dpt' with camber squared [-]";
    "QDZ6" => qdz6: 0.0, Ratio, "Peak residual torque Dmr' = Dmr/(Fz*R0) [-]";
    "QDZ7" => qdz7: 0.0, Ratio, "Variation of peak factor Dmr' with load [-]";
    "QDZ8" => qdz8: -0.05, Ratio, "Variation of peak factor Dmr' with camber [-]";
    "QDZ9" => qdz9: 0.0, Ratio, "Variation of peak factor Dmr' with camber and load [-]";
    "QDZ10" => qdz10: 0.0, Ratio, "Variation of peak factor Dmr with camber squared [-]";
    "QDZ11" => qdz11: 0.0, Ratio, "Variation of Dmr with camber squared and load [-]";
    "QEZ1" => qez1: 0.0, Ratio, "Trail curvature Ept at Fznom [-]";
    "QEZ2" => qez2: 0.0, Ratio, "Variation of curvature Ept with load [-]";
    "QEZ3" => qez3: 0.0, Ratio, "Variation of curvature Ept with load squared [-]";
    "QEZ4" => qez4: 0.0, Ratio, "Variation of curvature Ept with sign of Alpha-t [-]";
    "QEZ5" => qez5: 0.0, Ratio, "Variation of Ept with camber and sign Alpha-t [-]";
    "QHZ1" => qhz1: 0.0, Ratio, "Trail horizontal shift Sht at Fznom [-]";
    "QHZ2" => qhz2: 0.0, Ratio, "Variation of shift Sht with load [-]";
    "QHZ3" => qhz3: 0.0, Ratio, "Variation of shift Sht with camber [-]";
    "QHZ4" => qhz4: 0.0, Ratio, "Variation of shift Sht with camber and load [-]";
    "PPZ1" => ppz1: 0.0, Ratio, "effect of inflation pressure on length of pneumatic trail [-]";
    "PPZ2" => ppz2: 0.0, Ratio, "Influence of inflation pressure on residual aligning torque [-]";
    "SSZ1" => ssz1: 0.0, Ratio, "Nominal value of s/R0: effect of Fx on Mz [-]";
    "SSZ2" => ssz2: 0.0, Ratio, "Variation of distance s/R0 with Fy/Fznom [-]";
    "SSZ3" => ssz3: 0.0, Ratio, "Variation of distance s/R0 with camber [-]";
    "SSZ4" => ssz4: 0.0, Ratio, "Variation of distance s/R0 with load and camber [-]";
    "PDXP1" => pdxp1: 0.4, Ratio, "Peak Fx reduction due to spin [-]";
    "PDXP2" => pdxp2: 0.0, Ratio, "Variation of peak Fx reduction due to spin with load [-]";
    "PDXP3" => pdxp3: 0.0, Ratio, "Variation of peak Fx reduction due to spin with slip ratio [-]";
    "PKYP1" => pkyp1: 1.0, Ratio, "Cornering stiffness reduction due to spin [-]";
    "PDYP1" => pdyp1: 0.4, Ratio, "Peak Fy reduction due to spin [-]";
    "PDYP2" => pdyp2: 0.0, Ratio, "Variation of peak Fy reduction due to spin with load [-]";
    "PDYP3" => pdyp3: 0.0, Ratio, "Variation of peak Fy reduction due to spin with slip angle [-]";
    "PDYP4" => pdyp4: 0.0, Ratio, "Peak Fy reduction due to square root of spin [-]";
    "PHYP1" => phyp1: 1.0, Ratio, "Fy-alpha curve lateral shift limitation [-]";
    "PHYP2" => phyp2: 0.15, Ratio, "Fy-alpha curve maximum lateral shift [-]";
    "PHYP3" => phyp3: 0.0, Ratio, "Fy-alpha curve maximum lateral shift variation with load [-]";
    "PHYP4" => phyp4: -4.0, Ratio, "Fy-alpha curve maximum lateral shift curvature [-]";
    "PECP1" => pecp1: 0.5, Ratio, "Camber w.r.t. spin reduction factor parameter in camber stiffness [-]";
    "PECP2" => pecp2: 0.0, Ratio, "Camber w.r.t. spin reduction factor variation with load [-]";
    "QDTP1" => qdtp1: 10.0, Ratio, "Pneumatic trail reduction factor due to turn slip [-]";
    "QCRP1" => qcrp1: 0.2, Ratio, "Turning moment at constant turning and zero speed [-]";
    "QCRP2" => qcrp2: 0.1, Ratio, "Turn slip moment (at alpha = 90 deg) [-]";
    "QBRP1" => qbrp1: 0.1, Ratio, "Residual (spin) torque reduction factor due to side slip [-]";
    "QDRP1" => qdrp1: 1.0, Ratio, "Turn slip moment peak magnitude [-]";
    "LMP" => lmp: 1.0, Ratio, "Scale factor of parking moment [-]";
}

/// Keys of the ADAMS/TNO format that the steady-state evaluator does not use
/// (transient, contact, turn-slip, MF 6.2 vertical and metadata keys): read
/// without a warning and kept in the document.
pub const KNOWN_UNUSED_KEYS: &[&str] = &[
    "FILE_TYPE",
    "FILE_VERSION",
    "FILE_FORMAT",
    "LENGTH",
    "FORCE",
    "ANGLE",
    "MASS",
    "TIME",
    "FITTYP",
    "TYRESIDE",
    "ROAD_INCREMENT",
    "ROAD_DIRECTION",
    "PROPERTY_FILE_FORMAT",
    "USER_SUB_ID",
    "N_TIRE_STATES",
    "USE_MODE",
    "HMAX_LOCAL",
    "TIME_SWITCH_INTEG",
    "IXX",
    "IYY",
    "BELT_MASS",
    "BELT_IXX",
    "BELT_IYY",
    "GRAVITY",
    "MC_CONTOUR_A",
    "MC_CONTOUR_B",
    "Q_CAM",
    "LONGITUDINAL_STIFFNESS",
    "LATERAL_STIFFNESS",
    "YAW_STIFFNESS",
    "FREQ_LONG",
    "FREQ_LAT",
    "FREQ_YAW",
    "FREQ_WINDUP",
    "DAMP_LONG",
    "DAMP_LAT",
    "DAMP_YAW",
    "DAMP_WINDUP",
    "DAMP_RESIDUAL",
    "DAMP_VLOW",
    "Q_BVX",
    "Q_BVT",
    "PCFX1",
    "PCFX2",
    "PCFX3",
    "PCFY1",
    "PCFY2",
    "PCFY3",
    "PCMZ1",
    "Q_RA1",
    "Q_RA2",
    "Q_RB1",
    "Q_RB2",
    "ELLIPS_SHIFT",
    "ELLIPS_LENGTH",
    "ELLIPS_HEIGHT",
    "ELLIPS_ORDER",
    "ELLIPS_MAX_STEP",
    "ELLIPS_NWIDTH",
    "ELLIPS_NLENGTH",
    "LGAX",
    "LGAY",
    "LGAZ",
    "LSGKP",
    "LSGAL",
    "LGYR",
    "PTX1",
    "PTX2",
    "PTX3",
    "PTY1",
    "PTY2",
    "QTZ1",
    "MBELT",
    "Q_FCY2",
    "Q_CAM1",
    "Q_CAM2",
    "Q_CAM3",
    "Q_FYS1",
    "Q_FYS2",
    "Q_FYS3",
    "ENV_C1",
    "ENV_C2",
    "MESSAGES",
    "SWITCH_INTEG",
    "FUNCTION_NAME",
    "CONTACT_MODEL",
    "PRESSURE",
    "QBZ6",
    "QBZ7",
    "QBZ8",
    "QDZ5",
    "PTX4",
    "PTY3",
    "PTY4",
    "PTY5",
    "PTY6",
    "Q_A1",
    "Q_A2",
    "LKYP",
];

impl Coefficients {
    /// The Magic Formula scaling factors (`LFZO`, `LMUX`, `LMUY`, ...): the
    /// keys starting with `L` other than `LONGVL`.
    pub fn scaling_keys() -> impl Iterator<Item = &'static str> {
        Coefficients::KEYS.iter().map(|(k, _)| *k).filter(|k| k.starts_with('L') && *k != "LONGVL")
    }

    /// Multiply the scaling factor `key` (upper case) by `factor` [-];
    /// false (and nothing changed) if `key` is not a scaling factor.
    pub fn scale(&mut self, key: &str, factor: f64) -> bool {
        match self.get(key) {
            Some(v) if Coefficients::scaling_keys().any(|k| k == key) => self.set(key, v * factor),
            _ => false,
        }
    }
}

/// Keys that are never defaulted with a warning: required (an error when
/// absent where needed), informative only, or resolved by the model
/// (`INFLPRES` = `NOMPRES`).
pub(crate) const NOT_DEFAULTED_KEYS: &[&str] = &[
    "LONGVL",
    "UNLOADED_RADIUS",
    "FNOMIN",
    "VERTICAL_STIFFNESS",
    "NOMPRES",
    "INFLPRES",
    "WIDTH",
    "ASPECT_RATIO",
    "RIM_RADIUS",
    "RIM_WIDTH",
];

/// Keys of MF 6.x that an MF 5.2 (PAC2002) file does not have: pressure,
/// MF 6.1 camber and overturning terms, the 6.x vertical model, turn slip
/// coefficients that PAC2002 files name differently, and `LKYC`/`LKZC`
/// (PAC2002 uses `LGAY`/`LGAZ`).
pub(crate) const MF6_ONLY_KEYS: &[&str] = &[
    "PRESMIN",
    "PRESMAX",
    "PFZ1",
    "Q_RE0",
    "Q_V1",
    "Q_V2",
    "Q_FZ2",
    "Q_FCX",
    "Q_FCY",
    "BOTTOM_OFFST",
    "BOTTOM_STIFF",
    "LKYC",
    "LKZC",
    "PPX1",
    "PPX2",
    "PPX3",
    "PPX4",
    "RBX3",
    "QSX4",
    "QSX5",
    "QSX6",
    "QSX7",
    "QSX8",
    "QSX9",
    "QSX10",
    "QSX11",
    "QSX12",
    "QSX13",
    "QSX14",
    "PPMX1",
    "PEY5",
    "PKY4",
    "PKY5",
    "PKY6",
    "PKY7",
    "PPY1",
    "PPY2",
    "PPY3",
    "PPY4",
    "PPY5",
    "RBY4",
    "QSY5",
    "QSY6",
    "QSY7",
    "QSY8",
    "QDZ10",
    "QDZ11",
    "PPZ1",
    "PPZ2",
    "PDXP1",
    "PDXP2",
    "PDXP3",
    "PKYP1",
    "PDYP1",
    "PDYP2",
    "PDYP3",
    "PDYP4",
    "PHYP1",
    "PHYP2",
    "PHYP3",
    "PHYP4",
    "PECP1",
    "PECP2",
    "QDTP1",
    "QCRP1",
    "QCRP2",
    "QBRP1",
    "QDRP1",
    "LMP",
];

/// Keys of MF 5.2 only (not listed as absent from an MF 6.x file).
pub(crate) const MF52_ONLY_KEYS: &[&str] = &["PHY3"];

/// Values an MF 5.2 file takes for absent MF 6.x keys whose mfeval default
/// would otherwise change its results: no quadratic vertical term (the
/// MF 5.2 spring is linear) and no pressure range (MF 5.2 has no pressure).
pub(crate) const MF52_NEUTRAL: &[(&str, f64)] =
    &[("Q_FZ2", 0.0), ("PRESMIN", f64::NEG_INFINITY), ("PRESMAX", f64::INFINITY)];
