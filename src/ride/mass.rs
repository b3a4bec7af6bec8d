//! Mass breakdown: sprung and unsprung masses per axle, the sprung CG and
//! the sprung inertias, with the carried masses (driver, fuel) added to the
//! sprung mass.
//!
//! From the setup's total mass m, front distribution f and unsprung axle
//! masses m_uf, m_ur (given, or derived from the sprung distribution s as
//! m_uf = m f - (m - m_u) s, see `docs/thesis-corrections.md` "What the thesis leaves
//! open"):
//!
//! - sprung axle masses: m_sf = m f - m_uf (+ each carried mass's share), m_sr = m_s - m_sf
//! - sprung CG behind the front axle: a_s = L m_sr / m_s
//! - sprung CG height: h_s = (m h - m_uf h_uf - m_ur h_ur + sum_c m_c h_c) / m_s,
//!   the sum over the carried masses c (driver, fuel; `Setup::carried_masses`)
//! - inertias moved to the combined sprung CG by the parallel-axis theorem.

use crate::setup::Setup;

/// Masses and their positions, driver and fuel included [kg, m, kg m^2].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassBreakdown {
    /// Whole vehicle mass including driver and fuel [kg].
    pub total: f64,
    /// Sprung mass including driver and fuel [kg].
    pub sprung: f64,
    /// Sprung mass carried by the front axle, both wheels [kg].
    pub sprung_front: f64,
    /// Sprung mass carried by the rear axle, both wheels [kg].
    pub sprung_rear: f64,
    /// Unsprung mass of the front axle, both wheels [kg].
    pub unsprung_front: f64,
    /// Unsprung mass of the rear axle, both wheels [kg].
    pub unsprung_rear: f64,
    /// Wheelbase [m].
    pub wheelbase: f64,
    /// Sprung CG distance behind the front axle [m].
    pub sprung_cg_x: f64,
    /// Sprung CG height above ground [m].
    pub sprung_cg_height: f64,
    /// Whole-vehicle CG distance behind the front axle [m].
    pub cg_x: f64,
    /// Whole-vehicle CG height above ground [m].
    pub cg_height: f64,
    /// Unsprung CG height, front axle [m].
    pub unsprung_cg_height_front: f64,
    /// Unsprung CG height, rear axle [m].
    pub unsprung_cg_height_rear: f64,
    /// Sprung pitch inertia about the sprung CG [kg m^2].
    pub pitch_inertia: f64,
    /// Sprung roll inertia about the sprung CG [kg m^2].
    pub roll_inertia: f64,
    /// Whole-vehicle yaw inertia about its CG [kg m^2].
    pub yaw_inertia: f64,
}

impl MassBreakdown {
    /// Sprung mass per corner of an axle [kg].
    pub fn sprung_corner(&self, front: bool) -> f64 {
        if front { self.sprung_front / 2.0 } else { self.sprung_rear / 2.0 }
    }
    /// Unsprung mass per corner of an axle [kg].
    pub fn unsprung_corner(&self, front: bool) -> f64 {
        if front { self.unsprung_front / 2.0 } else { self.unsprung_rear / 2.0 }
    }
    /// Whole mass on one axle, both wheels [kg].
    pub fn axle_total(&self, front: bool) -> f64 {
        if front { self.sprung_front + self.unsprung_front } else { self.sprung_rear + self.unsprung_rear }
    }
}

/// The mass breakdown of a validated setup; `None` when the unsprung mass
/// cannot be resolved (validation reports that case).
pub fn mass_breakdown(setup: &Setup) -> Option<MassBreakdown> {
    let m = &setup.mass;
    let car = m.total.si();
    let length = setup.geometry.wheelbase.si();
    let (uf, ur) = m.unsprung.per_axle(car, m.front_distribution.si()).ok()?;
    let car_sprung = car - uf - ur;
    let car_sprung_front = car * m.front_distribution.si() - uf;
    let car_sprung_x = length * (car_sprung - car_sprung_front) / car_sprung;
    let (huf, hur) = (setup.front.unsprung_cg_height.si(), setup.rear.unsprung_cg_height.si());
    let car_sprung_h = (car * m.cg_height.si() - uf * huf - ur * hur) / car_sprung;

    // The driver and the fuel (`Setup::carried_masses`): point masses on
    // the centreline, each added to the sprung mass by the lever rule.
    let carried: Vec<(f64, f64, f64)> = setup
        .carried_masses()
        .into_iter()
        .map(|(_, c)| (c.mass.si(), c.x_from_front_axle.si(), c.cg_height.si()))
        .collect();
    let carried_mass: f64 = carried.iter().map(|c| c.0).sum();
    let sprung = car_sprung + carried_mass;
    let sprung_x = (car_sprung * car_sprung_x + carried.iter().map(|c| c.0 * c.1).sum::<f64>()) / sprung;
    let sprung_h = (car_sprung * car_sprung_h + carried.iter().map(|c| c.0 * c.2).sum::<f64>()) / sprung;
    let sprung_rear = sprung * sprung_x / length;
    let total = car + carried_mass;
    let cg_x = (sprung * sprung_x + ur * length) / total;
    let cg_height = (car * m.cg_height.si() + carried.iter().map(|c| c.0 * c.2).sum::<f64>()) / total;

    let shift = |mass: f64, dx: f64, dz: f64| mass * (dx * dx + dz * dz);
    let pitch = m.pitch_inertia.si()
        + shift(car_sprung, car_sprung_x - sprung_x, car_sprung_h - sprung_h)
        + carried.iter().map(|&(dm, dx, dh)| shift(dm, dx - sprung_x, dh - sprung_h)).sum::<f64>();
    let roll = m.roll_inertia.si()
        + shift(car_sprung, 0.0, car_sprung_h - sprung_h)
        + carried.iter().map(|&(dm, _, dh)| shift(dm, 0.0, dh - sprung_h)).sum::<f64>();
    let car_cg_x = (car_sprung * car_sprung_x + ur * length) / car;
    let yaw = m.yaw_inertia.si()
        + shift(car, car_cg_x - cg_x, 0.0)
        + carried.iter().map(|&(dm, dx, _)| shift(dm, dx - cg_x, 0.0)).sum::<f64>();

    Some(MassBreakdown {
        total,
        sprung,
        sprung_front: sprung - sprung_rear,
        sprung_rear,
        unsprung_front: uf,
        unsprung_rear: ur,
        wheelbase: length,
        sprung_cg_x: sprung_x,
        sprung_cg_height: sprung_h,
        cg_x,
        cg_height,
        unsprung_cg_height_front: huf,
        unsprung_cg_height_rear: hur,
        pitch_inertia: pitch,
        roll_inertia: roll,
        yaw_inertia: yaw,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};
    use crate::units::{Length, Mass};

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    /// Table 3.1 by hand: m_s = 208 - 43.15 = 164.85 kg;
    /// front axle total 0.45 x 208 = 93.6 kg, front sprung 0.43 x 164.85 =
    /// 70.8855 kg, so m_uf = 93.6 - 70.8855 = 22.7145 kg, m_ur = 20.4355 kg.
    /// Sprung CG height: (208 x 0.28 - 43.15 x 0.228) / 164.85 = 0.293616 m.
    #[test]
    fn table_3_1_split_by_hand() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let b = mass_breakdown(&setup).unwrap();
        assert!(close(b.sprung, 164.85, 1e-9));
        assert!(close(b.unsprung_front, 22.7145, 1e-9));
        assert!(close(b.unsprung_rear, 20.4355, 1e-9));
        assert!(close(b.sprung_front, 70.8855, 1e-9));
        assert!(close(b.sprung_cg_height, (208.0 * 0.28 - 43.15 * 0.228) / 164.85, 1e-12));
        // a_s = L (1 - 0.43) = 0.8721 m
        assert!(close(b.sprung_cg_x, 1.53 * 0.57, 1e-12));
        assert!(close(b.cg_x, 1.53 * 0.55, 1e-12));
    }

    /// A driver exactly at the sprung CG adds mass but no inertia and moves
    /// nothing; one placed elsewhere shifts the CG by the lever rule.
    #[test]
    fn driver_by_the_lever_rule() {
        let mut setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let bare = mass_breakdown(&setup).unwrap();
        setup.driver = Some(crate::setup::Driver {
            mass: Mass::new(70.0),
            x_from_front_axle: Length::new(bare.sprung_cg_x),
            cg_height: Length::new(bare.sprung_cg_height),
        });
        let with = mass_breakdown(&setup).unwrap();
        assert!(close(with.sprung, bare.sprung + 70.0, 1e-12));
        assert!(close(with.sprung_cg_x, bare.sprung_cg_x, 1e-12));
        assert!(close(with.pitch_inertia, bare.pitch_inertia, 1e-9));
        setup.driver.as_mut().unwrap().x_from_front_axle = Length::new(0.5);
        let moved = mass_breakdown(&setup).unwrap();
        let expected_x = (bare.sprung * bare.sprung_cg_x + 70.0 * 0.5) / (bare.sprung + 70.0);
        assert!(close(moved.sprung_cg_x, expected_x, 1e-12));
        // Front axle gains driver weight x (L - 0.5) / L.
        assert!(close(moved.sprung_front - bare.sprung_front, 70.0 * (1.53 - 0.5) / 1.53, 1e-9));
    }
    /// Fuel is carried exactly as the driver: with both given, the sprung
    /// mass gains both, and the sprung front axle mass gains each one's
    /// share by the lever rule, m_c (L - x_c) / L; the CG height is the
    /// mass-weighted mean of the bare car's and the two carried masses'.
    #[test]
    fn fuel_by_the_lever_rule() {
        let mut setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let bare = mass_breakdown(&setup).unwrap();
        let l = 1.53;
        let carried = |mass: f64, x: f64, h: f64| crate::setup::CarriedMass {
            mass: Mass::new(mass),
            x_from_front_axle: Length::new(x),
            cg_height: Length::new(h),
        };
        setup.driver = Some(carried(70.0, 0.6, 0.3));
        setup.fuel = Some(carried(5.0, 1.1, 0.2));
        let with = mass_breakdown(&setup).unwrap();
        assert!(close(with.sprung, bare.sprung + 75.0, 1e-12));
        assert!(close(with.total, bare.total + 75.0, 1e-12));
        let front_gain = 70.0 * (l - 0.6) / l + 5.0 * (l - 1.1) / l;
        assert!(close(with.sprung_front - bare.sprung_front, front_gain, 1e-9), "{}", with.sprung_front);
        assert!(close(with.sprung_rear - bare.sprung_rear, 75.0 - front_gain, 1e-9));
        let h = (bare.total * bare.cg_height + 70.0 * 0.3 + 5.0 * 0.2) / (bare.total + 75.0);
        assert!(close(with.cg_height, h, 1e-12));
        // The fuel alone moves the car as a driver of the same mass and place.
        setup.driver = None;
        let fuel_only = mass_breakdown(&setup).unwrap();
        setup.fuel = None;
        setup.driver = Some(carried(5.0, 1.1, 0.2));
        assert_eq!(fuel_only, mass_breakdown(&setup).unwrap());
    }
}
