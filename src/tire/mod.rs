//! Tyres: .tir property files and the Magic Formula (placeholder until its issue lands).
