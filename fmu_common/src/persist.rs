//! FMU states as bytes: each type writes and reads its own fields ([`Persist`], implemented
//! next to the type), and [`seal`] / [`unseal`] frame the result.
//!
//! Frame (little endian): the FMU's magic (8 bytes), the format version (u32), the total
//! length (u64), the GUID of the model description (38 bytes), the payload, and a 64-bit
//! FNV-1a checksum of everything before it. The checksum changes with any single changed
//! byte (each step of FNV-1a is a bijection of the hash), so every single-bit flip is
//! refused; it guards against accidents, not forgery.

use std::fmt;

/// Why bytes are not a state of this FMU, in words for the importer.
#[derive(Clone, Debug, PartialEq)]
pub struct Refused(pub String);

impl fmt::Display for Refused {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl Refused {
    pub fn new(why: impl Into<String>) -> Self {
        Refused(why.into())
    }
}

/// The bytes written so far.
#[derive(Default)]
pub struct Writer(Vec<u8>);

impl Writer {
    pub fn bytes(&mut self, b: &[u8]) {
        self.0.extend_from_slice(b);
    }
}

/// Bytes being read, with the position reached.
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, at: 0 }
    }

    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], Refused> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len()).ok_or_else(|| Refused::new("the serialized state ends early"))?;
        let b = &self.bytes[self.at..end];
        self.at = end;
        Ok(b)
    }

    /// Every byte read: trailing bytes mean the layout is not this version's.
    pub fn finish(self) -> Result<(), Refused> {
        if self.at != self.bytes.len() {
            return Err(Refused::new(format!("the serialized state has {} bytes left over after its last field", self.bytes.len() - self.at)));
        }
        Ok(())
    }
}

/// A type that writes its state to bytes and reads it back bit for bit. `read` refuses what
/// no value of the type can hold (a bool that is neither 0 nor 1, a count out of range); the
/// rules of the model (ranges, orders) are checked by the instance after reading.
pub trait Persist: Sized {
    fn write(&self, w: &mut Writer);
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused>;
}

impl Persist for f64 {
    fn write(&self, w: &mut Writer) {
        w.bytes(&self.to_bits().to_le_bytes());
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok(f64::from_bits(u64::read(r)?))
    }
}

impl Persist for u64 {
    fn write(&self, w: &mut Writer) {
        w.bytes(&self.to_le_bytes());
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok(u64::from_le_bytes(r.take(8)?.try_into().expect("8 bytes")))
    }
}

impl Persist for u32 {
    fn write(&self, w: &mut Writer) {
        w.bytes(&self.to_le_bytes());
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok(u32::from_le_bytes(r.take(4)?.try_into().expect("4 bytes")))
    }
}

impl Persist for i32 {
    fn write(&self, w: &mut Writer) {
        w.bytes(&self.to_le_bytes());
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok(i32::from_le_bytes(r.take(4)?.try_into().expect("4 bytes")))
    }
}

impl Persist for u16 {
    fn write(&self, w: &mut Writer) {
        w.bytes(&self.to_le_bytes());
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok(u16::from_le_bytes(r.take(2)?.try_into().expect("2 bytes")))
    }
}

impl Persist for usize {
    fn write(&self, w: &mut Writer) {
        (*self as u64).write(w);
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        usize::try_from(u64::read(r)?).map_err(|_| Refused::new("the serialized state holds a count beyond this platform's"))
    }
}

impl Persist for bool {
    fn write(&self, w: &mut Writer) {
        w.bytes(&[*self as u8]);
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        match r.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(Refused::new(format!("the serialized state holds a flag {b} that is neither 0 nor 1"))),
        }
    }
}

impl<T: Persist> Persist for Option<T> {
    fn write(&self, w: &mut Writer) {
        self.is_some().write(w);
        if let Some(v) = self {
            v.write(w);
        }
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok(if bool::read(r)? { Some(T::read(r)?) } else { None })
    }
}

impl<T: Persist, const N: usize> Persist for [T; N] {
    fn write(&self, w: &mut Writer) {
        for v in self {
            v.write(w);
        }
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        let mut v = Vec::with_capacity(N);
        for _ in 0..N {
            v.push(T::read(r)?);
        }
        Ok(v.try_into().unwrap_or_else(|_| unreachable!("N elements read")))
    }
}

/// A vector of reals: its length, then its values. A length the bytes left cannot hold is
/// refused before anything is allocated.
impl Persist for Vec<f64> {
    fn write(&self, w: &mut Writer) {
        self.len().write(w);
        for v in self {
            v.write(w);
        }
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        let n = usize::read(r)?;
        if n.checked_mul(8).is_none_or(|bytes| bytes > r.bytes.len() - r.at) {
            return Err(Refused::new(format!("the serialized state holds a list of {n} values, more than its bytes left")));
        }
        (0..n).map(|_| f64::read(r)).collect()
    }
}

impl<A: Persist, B: Persist> Persist for (A, B) {
    fn write(&self, w: &mut Writer) {
        self.0.write(w);
        self.1.write(w);
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok((A::read(r)?, B::read(r)?))
    }
}

impl<A: Persist, B: Persist, C: Persist> Persist for (A, B, C) {
    fn write(&self, w: &mut Writer) {
        self.0.write(w);
        self.1.write(w);
        self.2.write(w);
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok((A::read(r)?, B::read(r)?, C::read(r)?))
    }
}

/// `Persist` for a struct from one list of its fields, written and read in that order. The
/// read builds the struct from the list, so a field missing from it does not compile: the
/// list is complete, and it is the only one.
///
/// ```ignore
/// persist_fields!(Motion { z, v, pitch, pitch_rate });
/// persist_fields!([M: Model] Core<M> { state, model });   // with generics
/// ```
#[macro_export]
macro_rules! persist_fields {
    ([$($generics:tt)*] $ty:ty { $($field:ident),* $(,)? }) => {
        impl<$($generics)*> $crate::persist::Persist for $ty {
            fn write(&self, w: &mut $crate::persist::Writer) {
                $( $crate::persist::Persist::write(&self.$field, w); )*
            }
            fn read(r: &mut $crate::persist::Reader<'_>) -> Result<Self, $crate::persist::Refused> {
                Ok(Self { $( $field: $crate::persist::Persist::read(r)?, )* })
            }
        }
    };
    ($ty:ty { $($field:ident),* $(,)? }) => {
        $crate::persist_fields!([] $ty { $($field),* });
    };
}

/// A field an FMU state does not carry: it belongs to the instance (the resources folder the
/// core gives again after a restore), and reads back as its default.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NotSaved<T: Clone + Default>(pub T);

impl<T: Clone + Default> Persist for NotSaved<T> {
    fn write(&self, _w: &mut Writer) {}
    fn read(_r: &mut Reader<'_>) -> Result<Self, Refused> {
        Ok(NotSaved(T::default()))
    }
}

/// 64-bit FNV-1a.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ *b as u64).wrapping_mul(0x100_0000_01b3))
}

/// What identifies an FMU's states: its name (for messages), magic bytes, format version and
/// GUID.
#[derive(Clone, Copy, Debug)]
pub struct Format {
    pub name: &'static str,
    pub magic: &'static [u8; 8],
    pub version: u32,
    pub guid: &'static str,
}

const GUID_LEN: usize = 38;
/// The frame's header: magic, format version, total length, GUID.
pub const HEADER: usize = 8 + 4 + 8 + GUID_LEN;

/// `value` in the frame of the module's doc comment.
pub fn seal<T: Persist>(format: &Format, value: &T) -> Vec<u8> {
    let mut w = Writer::default();
    w.bytes(format.magic);
    format.version.write(&mut w);
    0u64.write(&mut w);
    let mut guid = [b' '; GUID_LEN];
    let g = format.guid.as_bytes();
    guid[..g.len().min(GUID_LEN)].copy_from_slice(&g[..g.len().min(GUID_LEN)]);
    w.bytes(&guid);
    value.write(&mut w);
    let mut b = w.0;
    let total = (b.len() + 8) as u64;
    b[12..20].copy_from_slice(&total.to_le_bytes());
    let sum = fnv1a(&b);
    b.extend_from_slice(&sum.to_le_bytes());
    b
}

/// The value framed in `bytes`, or why they are refused: another FMU's bytes, another
/// format version (both named), another build's GUID, a wrong length or checksum, or a
/// payload that does not read as `T` to its last byte.
pub fn unseal<T: Persist>(format: &Format, bytes: &[u8]) -> Result<T, Refused> {
    let name = format.name;
    if bytes.len() < HEADER + 8 || &bytes[..8] != format.magic {
        return Err(Refused::new(format!("the bytes are not a {name} state (wrong magic bytes or too short)")));
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != format.version {
        return Err(Refused::new(format!("the serialized state has format version {version}; this binary reads version {}", format.version)));
    }
    let total = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
    if total != bytes.len() as u64 {
        return Err(Refused::new(format!("the serialized state says it has {total} bytes, but {} were given", bytes.len())));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err(Refused::new("the serialized state's checksum does not match: the bytes are corrupted"));
    }
    let guid = &body[20..HEADER];
    if guid.trim_ascii_end() != format.guid.as_bytes() {
        return Err(Refused::new(format!(
            "the serialized state was saved by a {name} with another interface (GUID {}), not by this one ({})",
            String::from_utf8_lossy(guid.trim_ascii_end()),
            format.guid
        )));
    }
    let mut r = Reader::new(&body[HEADER..]);
    let value = T::read(&mut r)?;
    r.finish()?;
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    const F: Format = Format { name: "Test", magic: b"TestFMU1", version: 3, guid: "{01234567-89ab-cdef-0123-456789abcdef}" };

    type Sample = ([f64; 3], (Option<f64>, (bool, (u32, i32))));

    fn sample() -> Sample {
        ([1.5, -0.0, f64::MIN_POSITIVE], (Some(f64::NAN), (true, (7, -9))))
    }

    #[test]
    fn a_value_round_trips_bit_for_bit() {
        let b = seal(&F, &sample());
        let back: Sample = unseal(&F, &b).unwrap();
        assert_eq!(back.0.map(f64::to_bits), sample().0.map(f64::to_bits));
        assert!(back.1 .0.unwrap().is_nan());
        assert_eq!(back.1 .1, sample().1 .1);
    }

    /// Every single-bit flip anywhere in the bytes is refused (the argument in the module's
    /// doc comment, checked exhaustively).
    #[test]
    fn every_single_bit_flip_is_refused() {
        let b = seal(&F, &sample());
        for i in 0..b.len() * 8 {
            let mut bad = b.clone();
            bad[i / 8] ^= 1 << (i % 8);
            assert!(unseal::<Sample>(&F, &bad).is_err(), "bit {i} flipped was accepted");
        }
    }

    #[test]
    fn other_versions_lengths_and_guids_are_named() {
        let b = seal(&F, &sample());
        let older = Format { version: 2, ..F };
        let e = unseal::<Sample>(&F, &seal(&older, &sample())).unwrap_err().0;
        assert!(e.contains("format version 2") && e.contains("reads version 3"), "{e}");
        let e = unseal::<Sample>(&F, &b[..b.len() - 1]).unwrap_err().0;
        assert!(e.contains("bytes"), "{e}");
        let other = Format { guid: "{00000000-0000-0000-0000-000000000000}", ..F };
        let e = unseal::<Sample>(&F, &seal(&other, &sample())).unwrap_err().0;
        assert!(e.contains("another interface"), "{e}");
        let e = unseal::<Sample>(&Format { magic: b"OtherFMU", ..F }, &b).unwrap_err().0;
        assert!(e.contains("not a Test state"), "{e}");
    }

    #[test]
    fn a_payload_of_another_layout_is_refused() {
        let short = seal(&F, &(1.0f64, 2.0f64));
        assert!(unseal::<Sample>(&F, &short).unwrap_err().0.contains("ends early"));
        let long = seal(&F, &(sample(), 5u64));
        assert!(unseal::<Sample>(&F, &long).unwrap_err().0.contains("left over"));
        // a byte 2 where a flag is read
        let e = unseal::<(f64, bool)>(&F, &seal(&F, &(0.0f64, 2u32))).unwrap_err().0;
        assert!(e.contains("neither 0 nor 1"), "{e}");
    }
}
