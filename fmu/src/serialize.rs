//! The saved FMU state and its portable byte format (`fmi2SerializeFMUstate`).
//!
//! Layout, all integers and floats little-endian:
//!
//! | field | type |
//! |---|---|
//! | magic `ACSIMFMU` | 8 bytes |
//! | format version | u32 ([`FORMAT_VERSION`]) |
//! | payload length | u64 |
//! | payload | see [`SavedState`]; strings and vectors are u32-length-prefixed |
//! | CRC-32 (IEEE) of all bytes before it | u32 |
//!
//! Decoding checks every length against the bytes present, the checksum, the version and the
//! GUID: garbage gives an error, never undefined behaviour.

use acsim::{Event, EventKind, SimSnapshot};
use thiserror::Error;

use crate::fmi2::state_machine::State;

/// Magic bytes at the start of a serialized state.
pub const MAGIC: [u8; 8] = *b"ACSIMFMU";
/// Version of the byte format.
/// Version 2 added the actuator positions (`surfaces`) and the turbulence generator's words;
/// a version-1 state is refused with [`SerializeError::Version`].
pub const FORMAT_VERSION: u32 = 2;

/// The value of one variable in the instance's store.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
    /// String.
    String(String),
}

/// Everything an instance needs to continue from a saved point: its machine state, the
/// values of its parameters and inputs, and the model's numeric image.
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState {
    /// GUID of the model it belongs to.
    pub guid: String,
    /// State-machine state.
    pub machine: State,
    /// Parameter and input values, by value reference (outputs: `None`).
    pub store: Vec<Option<Value>>,
    /// The model's evolving data.
    pub image: Image,
}

/// A simulation's snapshot with plain vectors: the numbers a saved state holds.
pub type Snapshot = SimSnapshot<Vec<f64>, Vec<f64>>;

/// The numeric image of a running model. An aircraft fills it from its simulation's
/// snapshot; a discrete controller uses `trim` (its feed-forward) and, of `sim`, `state`
/// (its states), `controls` (its outputs), `t0_s`, `base_t_s`, `base_steps` (samples taken)
/// and `last_dt_s` (its sample time), and leaves the rest empty.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Image {
    /// The trimmed controls (aircraft) or the feed-forward (controller).
    pub trim: Vec<f64>,
    /// The simulation's snapshot.
    pub sim: Snapshot,
}

/// `snap` with its vectors converted: the state by `state`, the controls and the surfaces by
/// `controls` (told which, `"controls"` or `"surfaces"`), e.g. between an aircraft's
/// fixed-size vectors and a [`Snapshot`]'s. The first error stops the conversion.
pub fn map_snapshot<S, C, S2, C2, E>(
    snap: SimSnapshot<S, C>,
    state: impl FnOnce(S) -> Result<S2, E>,
    mut controls: impl FnMut(&'static str, C) -> Result<C2, E>,
) -> Result<SimSnapshot<S2, C2>, E> {
    Ok(SimSnapshot {
        state: state(snap.state)?,
        controls: controls("controls", snap.controls)?,
        surfaces: controls("surfaces", snap.surfaces)?,
        t0_s: snap.t0_s,
        base_t_s: snap.base_t_s,
        base_steps: snap.base_steps,
        last_dt_s: snap.last_dt_s,
        outside_mask: snap.outside_mask,
        end: snap.end,
        rk45_h_s: snap.rk45_h_s,
        events: snap.events,
        turbulence_words: snap.turbulence_words,
    })
}

/// Why bytes could not be decoded (or a state not encoded).
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SerializeError {
    /// Fewer bytes than the format needs.
    #[error("serialized FMU state truncated: needed {needed} bytes at offset {offset}, only {len} present")]
    Truncated {
        /// Offset of the read.
        offset: usize,
        /// Bytes needed.
        needed: usize,
        /// Bytes present.
        len: usize,
    },
    /// Not an acsim state.
    #[error("not a serialized acsim FMU state (bad magic bytes)")]
    BadMagic,
    /// Another format version.
    #[error(
        "serialized FMU state has format version {found}, this FMU reads version {FORMAT_VERSION}"
    )]
    Version {
        /// The version found.
        found: u32,
    },
    /// The checksum does not match.
    #[error("serialized FMU state is corrupt: CRC-32 {found:#010x}, expected {expected:#010x}")]
    Checksum {
        /// Stored checksum.
        found: u32,
        /// Computed checksum.
        expected: u32,
    },
    /// A field has an impossible value.
    #[error("serialized FMU state: invalid {field}: {problem}")]
    Invalid {
        /// Field.
        field: &'static str,
        /// What is wrong.
        problem: String,
    },
    /// The state belongs to another model.
    #[error("serialized FMU state belongs to the model with GUID {found}, this is {expected}")]
    WrongModel {
        /// The GUID in the state.
        found: String,
        /// This model's GUID.
        expected: String,
    },
}

/// CRC-32 (IEEE 802.3, reflected, as zip uses), bytewise.
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= b as u32;
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn str(&mut self, s: &str) {
        self.u32(s.len() as u32);
        self.0.extend_from_slice(s.as_bytes());
    }
    fn f64s(&mut self, v: &[f64]) {
        self.u32(v.len() as u32);
        v.iter().for_each(|x| self.f64(*x));
    }
    fn event(&mut self, e: &Event) -> Result<(), SerializeError> {
        self.f64(e.t_s);
        match &e.kind {
            EventKind::EnvelopeExit {
                name,
                value,
                min,
                max,
            } => {
                self.u8(0);
                self.str(name);
                [*value, *min, *max].iter().for_each(|x| self.f64(*x));
            }
            EventKind::EnvelopeReentry { name, value } => {
                self.u8(1);
                self.str(name);
                self.f64(*value);
            }
            EventKind::GroundContact { alt_ft } => {
                self.u8(2);
                self.f64(*alt_ft);
            }
            other => {
                return Err(SerializeError::Invalid {
                    field: "event",
                    problem: format!("cannot serialize event {other:?}"),
                })
            }
        }
        Ok(())
    }
}

struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], SerializeError> {
        if self.b.len() - self.pos < n {
            return Err(SerializeError::Truncated {
                offset: self.pos,
                needed: n,
                len: self.b.len(),
            });
        }
        let s = &self.b[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, SerializeError> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, SerializeError> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, SerializeError> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, SerializeError> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn len(&mut self, elem: usize) -> Result<usize, SerializeError> {
        let n = self.u32()? as usize;
        // Reject lengths the remaining bytes cannot hold before allocating anything.
        if n.saturating_mul(elem) > self.b.len() - self.pos {
            return Err(SerializeError::Truncated {
                offset: self.pos,
                needed: n * elem,
                len: self.b.len(),
            });
        }
        Ok(n)
    }
    fn str(&mut self, field: &'static str) -> Result<String, SerializeError> {
        let n = self.len(1)?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| SerializeError::Invalid {
            field,
            problem: "not UTF-8".into(),
        })
    }
    fn f64s(&mut self) -> Result<Vec<f64>, SerializeError> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    fn event(
        &mut self,
        name_of: &dyn Fn(&str) -> Option<&'static str>,
    ) -> Result<Event, SerializeError> {
        let t_s = self.f64()?;
        let name = |r: &mut Self| {
            let s = r.str("event name")?;
            name_of(&s).ok_or(SerializeError::Invalid {
                field: "event name",
                problem: format!("unknown variable `{s}`"),
            })
        };
        let kind = match self.u8()? {
            0 => {
                let name = name(self)?;
                EventKind::EnvelopeExit {
                    name,
                    value: self.f64()?,
                    min: self.f64()?,
                    max: self.f64()?,
                }
            }
            1 => {
                let name = name(self)?;
                EventKind::EnvelopeReentry {
                    name,
                    value: self.f64()?,
                }
            }
            2 => EventKind::GroundContact {
                alt_ft: self.f64()?,
            },
            k => {
                return Err(SerializeError::Invalid {
                    field: "event kind",
                    problem: format!("{k}"),
                })
            }
        };
        Ok(Event { t_s, kind })
    }
}

fn machine_code(s: State) -> u8 {
    match s {
        State::Instantiated => 0,
        State::InitializationMode => 1,
        State::StepComplete => 2,
        State::StepFailed => 3,
        State::Terminated => 4,
        State::Error => 5,
        State::EventMode => 6,
        State::ContinuousTimeMode => 7,
    }
}

fn machine_from(c: u8) -> Result<State, SerializeError> {
    Ok(match c {
        0 => State::Instantiated,
        1 => State::InitializationMode,
        2 => State::StepComplete,
        3 => State::StepFailed,
        4 => State::Terminated,
        5 => State::Error,
        6 => State::EventMode,
        7 => State::ContinuousTimeMode,
        _ => {
            return Err(SerializeError::Invalid {
                field: "machine state",
                problem: format!("{c}"),
            })
        }
    })
}

impl SavedState {
    /// Encode in the portable format.
    pub fn to_bytes(&self) -> Result<Vec<u8>, SerializeError> {
        let mut p = Writer(Vec::with_capacity(512));
        p.str(&self.guid);
        p.u8(machine_code(self.machine));
        p.u32(self.store.len() as u32);
        for v in &self.store {
            match v {
                None => p.u8(0),
                Some(Value::Real(x)) => {
                    p.u8(1);
                    p.f64(*x)
                }
                Some(Value::Integer(x)) => {
                    p.u8(2);
                    p.u32(*x as u32)
                }
                Some(Value::Boolean(x)) => {
                    p.u8(3);
                    p.u8(*x as u8)
                }
                Some(Value::String(s)) => {
                    p.u8(4);
                    p.str(s)
                }
            }
        }
        p.f64s(&self.image.trim);
        let m = &self.image.sim;
        p.f64s(&m.state);
        p.f64s(&m.controls);
        p.f64s(&m.surfaces);
        p.f64(m.t0_s);
        p.f64(m.base_t_s);
        p.u64(m.base_steps);
        p.f64(m.last_dt_s);
        p.u64(m.outside_mask);
        p.f64(m.rk45_h_s);
        match &m.turbulence_words {
            None => p.u8(0),
            Some(w) => {
                p.u8(1);
                p.u32(w.len() as u32);
                w.iter().for_each(|x| p.u64(*x));
            }
        }
        match &m.end {
            None => p.u8(0),
            Some(e) => {
                p.u8(1);
                p.event(e)?;
            }
        }
        p.u32(m.events.len() as u32);
        for e in &m.events {
            p.event(e)?;
        }
        let mut out = Writer(Vec::with_capacity(p.0.len() + 24));
        out.0.extend_from_slice(&MAGIC);
        out.u32(FORMAT_VERSION);
        out.u64(p.0.len() as u64);
        out.0.extend_from_slice(&p.0);
        let crc = crc32(&out.0);
        out.u32(crc);
        Ok(out.0)
    }

    /// Decode bytes made by [`SavedState::to_bytes`] for the model `guid`; `name_of` maps
    /// an envelope variable's name to the model's static name.
    pub fn from_bytes(
        bytes: &[u8],
        guid: &str,
        name_of: &dyn Fn(&str) -> Option<&'static str>,
    ) -> Result<SavedState, SerializeError> {
        let mut r = Reader { b: bytes, pos: 0 };
        if r.take(8)? != MAGIC {
            return Err(SerializeError::BadMagic);
        }
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(SerializeError::Version { found: version });
        }
        let n = r.u64()?;
        let total = 20usize
            .checked_add(n as usize)
            .and_then(|x| x.checked_add(4));
        match total {
            Some(t) if t == bytes.len() => {}
            _ => {
                return Err(SerializeError::Invalid {
                    field: "length",
                    problem: format!(
                        "payload length {n} does not match the {} bytes given",
                        bytes.len()
                    ),
                })
            }
        }
        let body = &bytes[..bytes.len() - 4];
        let found = u32::from_le_bytes(bytes[bytes.len() - 4..].try_into().expect("4 bytes"));
        let expected = crc32(body);
        if found != expected {
            return Err(SerializeError::Checksum { found, expected });
        }
        let mut r = Reader { b: body, pos: 20 };
        let g = r.str("guid")?;
        if g != guid {
            return Err(SerializeError::WrongModel {
                found: g,
                expected: guid.into(),
            });
        }
        let machine = machine_from(r.u8()?)?;
        let n_store = r.len(1)?;
        let mut store = Vec::with_capacity(n_store);
        for _ in 0..n_store {
            store.push(match r.u8()? {
                0 => None,
                1 => Some(Value::Real(r.f64()?)),
                2 => Some(Value::Integer(r.u32()? as i32)),
                3 => Some(Value::Boolean(r.u8()? != 0)),
                4 => Some(Value::String(r.str("string value")?)),
                t => {
                    return Err(SerializeError::Invalid {
                        field: "value tag",
                        problem: format!("{t}"),
                    })
                }
            });
        }
        let trim = r.f64s()?;
        let state = r.f64s()?;
        let controls = r.f64s()?;
        let surfaces = r.f64s()?;
        let (t0_s, base_t_s, base_steps, last_dt_s, outside_mask, rk45_h_s) =
            (r.f64()?, r.f64()?, r.u64()?, r.f64()?, r.u64()?, r.f64()?);
        let turbulence_words = match r.u8()? {
            0 => None,
            1 => {
                let n = r.len(8)?;
                Some((0..n).map(|_| r.u64()).collect::<Result<Vec<_>, _>>()?)
            }
            f => {
                return Err(SerializeError::Invalid {
                    field: "turbulence flag",
                    problem: format!("{f}"),
                })
            }
        };
        let end = match r.u8()? {
            0 => None,
            1 => Some(r.event(name_of)?),
            f => {
                return Err(SerializeError::Invalid {
                    field: "end flag",
                    problem: format!("{f}"),
                })
            }
        };
        let n_events = r.len(17)?;
        let events = (0..n_events)
            .map(|_| r.event(name_of))
            .collect::<Result<Vec<_>, _>>()?;
        if r.pos != body.len() {
            return Err(SerializeError::Invalid {
                field: "length",
                problem: format!("{} trailing bytes", body.len() - r.pos),
            });
        }
        Ok(SavedState {
            guid: g,
            machine,
            store,
            image: Image {
                trim,
                sim: SimSnapshot {
                    state,
                    controls,
                    surfaces,
                    t0_s,
                    base_t_s,
                    base_steps,
                    last_dt_s,
                    outside_mask,
                    end,
                    rk45_h_s,
                    events,
                    turbulence_words,
                },
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> SavedState {
        SavedState {
            guid: "{g}".into(),
            machine: State::StepComplete,
            store: vec![
                Some(Value::Real(0.5)),
                None,
                Some(Value::Integer(-3)),
                Some(Value::Boolean(true)),
                Some(Value::String("a%s".into())),
            ],
            image: Image {
                trim: vec![0.1, -2.0],
                sim: SimSnapshot {
                    state: vec![500.0, 0.03],
                    controls: vec![0.1, -2.0],
                    surfaces: vec![0.1, -1.5],
                    turbulence_words: Some(vec![7, u64::MAX, 0]),
                    t0_s: 0.0,
                    base_t_s: 1.0,
                    base_steps: 7,
                    last_dt_s: 0.01,
                    outside_mask: 2,
                    end: Some(Event {
                        t_s: 2.0,
                        kind: EventKind::GroundContact { alt_ft: -1.0 },
                    }),
                    rk45_h_s: 0.01,
                    events: vec![Event {
                        t_s: 1.5,
                        kind: EventKind::EnvelopeExit {
                            name: "alpha_rad",
                            value: 1.0,
                            min: -0.1,
                            max: 0.7,
                        },
                    }],
                },
            },
        }
    }

    fn names(s: &str) -> Option<&'static str> {
        ["alpha_rad"].into_iter().find(|n| *n == s)
    }

    #[test]
    fn a_version_1_state_is_refused_with_a_typed_error() {
        let mut b = sample().to_bytes().unwrap();
        b[8..12].copy_from_slice(&1u32.to_le_bytes());
        let n = b.len();
        let crc = crc32(&b[..n - 4]);
        b[n - 4..].copy_from_slice(&crc.to_le_bytes());
        let e = SavedState::from_bytes(&b, "{g}", &names).unwrap_err();
        assert_eq!(e, SerializeError::Version { found: 1 });
        assert!(e
            .to_string()
            .contains("format version 1, this FMU reads version 2"));
    }

    #[test]
    fn crc32_check_value() {
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    }

    #[test]
    fn round_trip_and_every_corruption_is_an_error() {
        let s = sample();
        let b = s.to_bytes().unwrap();
        assert_eq!(SavedState::from_bytes(&b, "{g}", &names).unwrap(), s);
        assert!(matches!(
            SavedState::from_bytes(&b, "{h}", &names),
            Err(SerializeError::WrongModel { .. })
        ));
        for i in 0..b.len() {
            let mut c = b.clone();
            c[i] ^= 0x5a;
            assert!(
                SavedState::from_bytes(&c, "{g}", &names).is_err(),
                "flip at {i}"
            );
        }
        for n in 0..b.len() {
            assert!(
                SavedState::from_bytes(&b[..n], "{g}", &names).is_err(),
                "truncated to {n}"
            );
        }
    }
}
