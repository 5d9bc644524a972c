//! (issue 4: decision) — identifiability
