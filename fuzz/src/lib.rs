//! The fuzz targets' bodies ([`harness`]), shared with the test suite's reach test.

pub mod harness;
