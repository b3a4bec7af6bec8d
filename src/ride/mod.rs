//! Ride calculations.
