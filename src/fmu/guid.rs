//! GUIDs as content hashes: a model's GUID changes exactly when what defines it changes.

use sha2::{Digest, Sha256};

/// The first 16 bytes of the SHA-256 of `bytes`, as `{8-4-4-4-12}` hex digits.
pub fn of(bytes: &[u8]) -> String {
    let h = Sha256::digest(bytes);
    let x: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &x[0..8], &x[8..12], &x[12..16], &x[16..20], &x[20..32])
}
