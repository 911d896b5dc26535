//! Where a car's reference speed comes from: one of the standard cycles shipped in the FMU's
//! resources, a user's CSV file, or an input from another team's driver or route model.

use crate::fmi_enum;
use crate::model::Env;
use crate::physics::drive_cycle::DriveCycle;
use crate::variables::Text;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The one table of the shipped cycles: the enumeration, the file each item reads, and the
/// FMU resources that ship them.
macro_rules! cycles {
    ($($variant:ident = $value:literal, $item:literal, $file:literal, $description:literal;)+) => {
        fmi_enum! {
            /// A standard driving cycle shipped in resources/ (data/cycles in this repository).
            pub enum Cycle: CYCLE = "Cycle", "Standard driving cycles shipped in resources/" {
                $($variant = $value, $item, $description;)+
            }
        }

        impl Cycle {
            /// The cycle's file in the FMU's resources/.
            pub fn file(self) -> &'static str {
                match self {
                    $(Cycle::$variant => $file,)+
                }
            }
        }

        /// The resources of a car FMU: every cycle, and the cycles' provenance.
        pub const CYCLE_RESOURCES: &[(&str, &str)] = &[
            $(($file, concat!("data/cycles/", $file)),)+
            ("cycles.md", "data/cycles/README.md"),
        ];
    };
}

cycles! {
    Nedc = 1, "NEDC", "nedc.csv", "New European Driving Cycle, 1180 s";
    Ece15 = 2, "ECE15", "ece15.csv", "ECE-15 urban cycle, 195 s";
    Eudc = 3, "EUDC", "eudc.csv", "extra-urban cycle, 400 s";
    Nycc = 4, "NYCC", "nycc.csv", "New York City Cycle, 598 s";
    Ftp75 = 5, "FTP75", "ftp75.csv", "EPA FTP-75, 1874 s";
    Jpn15 = 6, "JPN15", "jpn15.csv", "Japanese 15-mode, 231 s";
    Udds = 7, "UDDS", "udds.csv", "EPA UDDS, 1369 s";
    Hwfet = 8, "HWFET", "hwfet.csv", "EPA highway cycle, 765 s";
    Us06 = 9, "US06", "us06.csv", "EPA US06, 600 s";
    Wltc3b = 10, "WLTC3b", "wltc3b.csv", "WLTC class 3b, 1800 s";
    Jpn1015 = 11, "JPN1015", "jpn1015.csv", "Japanese 10-15 mode, 660 s";
}

fmi_enum! {
    pub enum SpeedSource: SPEED_SOURCE = "SpeedSource", "Where the reference speed comes from" {
        Cycle = 1, "cycle", "the standard cycle named by 'cycle', repeated 'repetitions' times";
        File = 2, "file", "the CSV named by cycleFile (time_s,speed_kmh)";
        Input = 3, "input", "the speedReference input, from another team's driver or route model";
    }
}

/// The reference speed: its parameters, its input, and the cycle read at initialization.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Reference {
    pub source: SpeedSource,
    pub cycle_choice: Cycle,
    pub cycle_file: Text,
    pub repetitions: i32,
    /// The speedReference input, m/s.
    pub input: f64,
    pub cycle: Option<DriveCycle>,
    /// Where the last lookup was in the cycle: stepping forward, the next one is cheap.
    pub cursor: usize,
}

impl Default for Reference {
    fn default() -> Self {
        Reference {
            source: SpeedSource::Cycle,
            cycle_choice: Cycle::Nedc,
            cycle_file: "".into(),
            repetitions: 1,
            input: 0.0,
            cycle: None,
            cursor: 1,
        }
    }
}

impl Reference {
    /// Reads the cycle the parameters name (none for an input).
    pub fn load(&mut self, env: &dyn Env) -> Result<(), String> {
        let reps = self.repetitions.max(1) as u32;
        self.cycle = match self.source {
            SpeedSource::Cycle => {
                let dir = env.resource_dir().ok_or(
                    "the standard cycles are read from the FMU's resources, but no fmuResourceLocation was given",
                )?;
                Some(DriveCycle::from_csv(&*env.table(&dir.join(self.cycle_choice.file()))?, reps)?)
            }
            SpeedSource::File => {
                if self.cycle_file.is_empty() {
                    return Err("speedSource = file needs cycleFile".into());
                }
                Some(DriveCycle::from_csv(&*env.table(&PathBuf::from(&*self.cycle_file))?, reps)?)
            }
            SpeedSource::Input => None,
        };
        self.cursor = 1;
        Ok(())
    }

    /// The reference at time t, m/s.
    #[inline]
    pub fn at(&self, t: f64) -> f64 {
        match (&self.cycle, self.source) {
            (_, SpeedSource::Input) => self.input,
            (Some(c), _) => c.speed_at(t),
            (None, _) => 0.0,
        }
    }

    /// `at` for a caller moving forward in time.
    /// When the reference, at rest at t, next moves (`DriveCycle::at_rest_until`); an input is
    /// held over the host's step, so at rest it stays so to the step's end. None when moving.
    pub fn at_rest_until(&mut self, t: f64) -> Option<f64> {
        match (&self.cycle, self.source) {
            (Some(c), SpeedSource::Cycle | SpeedSource::File) => c.at_rest_until(t, &mut self.cursor),
            (_, SpeedSource::Input) => (self.input <= 0.0).then_some(f64::INFINITY),
            (None, _) => None,
        }
    }

    #[inline]
    pub fn stepping(&mut self, t: f64) -> f64 {
        match (&self.cycle, self.source) {
            (Some(c), SpeedSource::Cycle | SpeedSource::File) => c.speed_near(t, &mut self.cursor),
            _ => self.at(t),
        }
    }
}
