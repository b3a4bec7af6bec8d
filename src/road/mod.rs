//! Roads: ISO 8608 profiles (placeholder until its issue lands).
