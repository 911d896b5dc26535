//! FMU states: a snapshot of everything that determines an instance's future, and its
//! serialized form.
//!
//! Format, version 1 (all integers little-endian):
//!   8 bytes  magic "PTFMUST\0"
//!   2 bytes  format version
//!   38 bytes the GUID of the FMU it was taken from (a state of another interface is refused)
//!   8 bytes  payload length n
//!   n bytes  payload: the snapshot, bincode-encoded (serde)
//!   4 bytes  CRC-32 of everything before it
//! Any mismatch, truncation or trailing byte is an error before a single field is decoded.

use super::state::FmiState;
use crate::model::Model;
use bincode::Options;
use serde::{Deserialize, Serialize};

const MAGIC: &[u8; 8] = b"PTFMUST\0";
const VERSION: u16 = 1;
const GUID_LEN: usize = 38;
const HEADER: usize = 8 + 2 + GUID_LEN + 8;

#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct Snapshot<M: Model> {
    pub model: M,
    pub state: FmiState,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    pub terminate_requested: bool,
}

fn codec() -> impl Options {
    bincode::DefaultOptions::new().with_fixint_encoding().with_little_endian().reject_trailing_bytes()
}

fn guid_bytes(guid: &str) -> [u8; GUID_LEN] {
    let mut g = [b' '; GUID_LEN];
    let src = guid.as_bytes();
    let n = src.len().min(GUID_LEN);
    g[..n].copy_from_slice(&src[..n]);
    g
}

impl<M: Model> Snapshot<M> {
    pub fn serialize(&self, guid: &str) -> Result<Vec<u8>, String> {
        let payload = codec().serialize(self).map_err(|e| format!("cannot encode the state: {e}"))?;
        let mut out = Vec::with_capacity(HEADER + payload.len() + 4);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&guid_bytes(guid));
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        let crc = crc32fast::hash(&out);
        out.extend_from_slice(&crc.to_le_bytes());
        Ok(out)
    }

    pub fn deserialize(bytes: &[u8], guid: &str) -> Result<Self, String> {
        if bytes.len() < HEADER + 4 {
            return Err(format!("serialized state is {} bytes, shorter than its header", bytes.len()));
        }
        if &bytes[..8] != MAGIC {
            return Err("these bytes are not a serialized state of this project's FMUs".into());
        }
        let version = u16::from_le_bytes([bytes[8], bytes[9]]);
        if version != VERSION {
            return Err(format!("serialized state has format version {version}, this FMU reads {VERSION}"));
        }
        let (body, crc) = bytes.split_at(bytes.len() - 4);
        if crc32fast::hash(body) != u32::from_le_bytes(crc.try_into().expect("4 bytes")) {
            return Err("serialized state is corrupted (checksum mismatch)".into());
        }
        if bytes[10..10 + GUID_LEN] != guid_bytes(guid) {
            let theirs = String::from_utf8_lossy(&bytes[10..10 + GUID_LEN]);
            return Err(format!("serialized state belongs to FMU {}, not to {guid}", theirs.trim()));
        }
        let n = u64::from_le_bytes(bytes[10 + GUID_LEN..HEADER].try_into().expect("8 bytes"));
        if n != (body.len() - HEADER) as u64 {
            return Err(format!(
                "serialized state declares {n} payload bytes but holds {}",
                body.len() - HEADER
            ));
        }
        let snap: Self = codec()
            .with_limit(n)
            .deserialize(&body[HEADER..])
            .map_err(|e| format!("serialized state cannot be decoded: {e}"))?;
        snap.check_values()?;
        Ok(snap)
    }

    /// What the declarations promise of any state the layer hands out: every Real finite, every
    /// parameter and input within its declared range (enumerations are checked as they decode).
    /// A state that passed the checksum but not this was made by hand, not by this FMU.
    fn check_values(&self) -> Result<(), String> {
        use crate::variables::{Access, Causality};
        for v in M::variables() {
            let (x, ranged) = match &v.access {
                Access::Real { get, .. } => (get.call(&self.model), true),
                Access::Integer { get, .. } => (get.call(&self.model) as f64, true),
                _ => continue,
            };
            let declared = matches!(v.causality, Causality::Parameter | Causality::Input);
            let outside = v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi);
            if !x.is_finite() || (ranged && declared && outside) {
                return Err(format!(
                    "serialized state holds '{}' = {x}, which this FMU never produces",
                    v.name
                ));
            }
        }
        Ok(())
    }
}
