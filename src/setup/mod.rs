//! The car as data.
