//! The reference cases that tests, benchmarks, examples and figures share, typed once.
//!
//! [`table1`] is the paper's Table 1 (Bahrami et al. 2004): SS 304 on SS 304, E' =
//! 112.1 GPa, rho = 25 mm, sigma = 1.41 um, m = 0.107, F = 50 N, the Vickers microhardness
//! of Hegazy's specimens (c1 = 6.27 GPa, c2 = -0.15); `examples/table1.toml` is the same
//! case as a file.

/// The paper's Table 1.
pub mod table1 {
    use crate::mechanics::hardness::Microhardness;
    use crate::mechanics::solver::Problem;
    use crate::surfaces::surface::EquivalentContact;

    /// Effective modulus E', Pa.
    pub const MODULUS: f64 = 112.1e9;
    /// Equivalent radius rho, m.
    pub const RADIUS: f64 = 0.025;
    /// Equivalent RMS roughness sigma, m.
    pub const ROUGHNESS: f64 = 1.41e-6;
    /// Equivalent mean absolute slope m.
    pub const SLOPE: f64 = 0.107;
    /// Load F, N.
    pub const LOAD: f64 = 50.0;
    /// Vickers coefficient c1, Pa.
    pub const VICKERS_C1: f64 = 6.27e9;
    /// Vickers exponent c2.
    pub const VICKERS_C2: f64 = -0.15;
    /// The thermal conductivity of SS 304 the README's thermal examples use, W/(m K).
    pub const CONDUCTIVITY: f64 = 16.6;

    /// The equivalent contact.
    pub fn contact() -> EquivalentContact {
        EquivalentContact::new(MODULUS, RADIUS, ROUGHNESS, Some(SLOPE)).expect("Table 1 is valid")
    }

    /// The Vickers microhardness.
    pub fn hardness() -> Microhardness {
        Microhardness::vickers(VICKERS_C1, VICKERS_C2).expect("Table 1 is valid")
    }

    /// The full model's problem (plastic microcontacts, the Vickers microhardness).
    pub fn problem() -> Problem {
        Problem::plastic(contact(), LOAD, hardness()).expect("Table 1 is valid")
    }

    /// The problem at another load, N.
    pub fn problem_at(load: f64) -> Result<Problem, roughcontact_core::ParamError> {
        Problem::plastic(contact(), load, hardness())
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn table1_is_the_papers() {
        let p = super::table1::problem();
        // the paper's alpha and tau (Eqs. 22, 23), as nondim's test has them
        assert!((p.alpha() / 0.855_556 - 1.0).abs() < 1e-5);
        assert!((p.tau() / 123.164_3 - 1.0).abs() < 1e-6);
    }
}
