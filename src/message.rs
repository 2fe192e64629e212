//! City → EV messages with a size. Every transmission is one message: a header and one report
//! per object, at bit widths modelled on the ETSI Collective Perception Message (CPM, ETSI TS
//! 103 324) and its common data dictionary. A step in which nothing is sent costs 0 bytes.
//!
//! | part | field | bits |
//! |---|---|---|
//! | header | ITS PDU header: protocol version 8, message id 8, station id 32 | 48 |
//! | header | management container: reference time 42; reference position: latitude 32, longitude 32, position confidence ellipse 40, altitude 23 | 169 |
//! | header | perceived-object container: number of objects 8; encoding preamble 16 | 24 |
//! | object | object id 16, measurement delta time 12 | 28 |
//! | object | x and y position: value 18 + confidence 12, each | 60 |
//! | object | x and y velocity: value 15 + confidence 7, each | 44 |
//! | object | classification (pedestrian) 8 + confidence 7; optional-field preamble 8 | 23 |
//!
//! | free space | "road clear until s": start and end along the road 2 × 18, confidence 7, preamble 8 | 51 |
//!
//! Defaults: 241 header bits, 155 bits per object and 51 per free-space report; a message is
//! rounded up to whole bytes.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// The encoding's sizes, in bits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MessageConfig {
    /// Bits of a message header (default 241: see the module docs).
    pub header_bits: u32,
    /// Bits per object report (default 155: see the module docs).
    pub object_bits: u32,
    /// Bits per free-space report "road clear until s" (default 51: see the module docs).
    pub free_space_bits: u32,
}

impl Default for MessageConfig {
    fn default() -> Self {
        MessageConfig {
            header_bits: 241,
            object_bits: 155,
            free_space_bits: 51,
        }
    }
}

impl MessageConfig {
    /// Bytes of one message carrying `objects` object reports (0 when nothing is sent).
    #[inline]
    pub fn bytes(&self, objects: u32) -> u32 {
        self.bytes_with(objects, 0)
    }

    /// Bytes of one message carrying `objects` object reports and `free` free-space reports.
    #[inline]
    pub fn bytes_with(&self, objects: u32, free: u32) -> u32 {
        if objects == 0 && free == 0 {
            return 0;
        }
        let bits = self.header_bits as u64
            + objects as u64 * self.object_bits as u64
            + free as u64 * self.free_space_bits as u64;
        bits.div_ceil(8).min(u32::MAX as u64) as u32
    }

    /// Checks the sizes; the error names the key.
    pub fn validate(&self) -> Result<()> {
        if self.object_bits == 0 {
            return Err(Error::input(
                "config key message.object_bits",
                "an object report needs at least one bit",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes() {
        let m = MessageConfig::default();
        assert_eq!(m.bytes(0), 0);
        assert_eq!(m.bytes(1), (241u32 + 155).div_ceil(8)); // 50 bytes
        assert_eq!(m.bytes(1), 50);
        assert_eq!(m.bytes(10), (241u32 + 1550).div_ceil(8));
        assert_eq!(m.bytes_with(0, 1), (241u32 + 51).div_ceil(8));
        assert_eq!(m.bytes_with(0, 0), 0);
        assert!(MessageConfig {
            object_bits: 0,
            ..m
        }
        .validate()
        .is_err());
    }
}
