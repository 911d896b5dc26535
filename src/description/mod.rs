//! modelDescription.xml (FMI 2.0 and 3.0), the documentation page and the GUID, all generated
//! from a model's declarations (`Model::INFO` and `Model::variables()`).

mod check;
mod html;
mod xml;
pub mod xml3;

pub use check::check_declarations;
pub use html::documentation_html;
pub use xml::{model_description, LOG_CATEGORIES_OF_LAYER};

use crate::model::Model;
use sha2::{Digest, Sha256};

/// The GUID is a digest of the interface: the model description with an empty GUID attribute.
/// The same declarations always give the same GUID; any change to them gives a new one, so an
/// importer never pairs a binary with a description it was not built from.
pub fn guid<M: Model>() -> Result<String, String> {
    let text = xml::render::<M>("")?;
    Ok(guid_of(&text))
}

pub(crate) fn guid_of(unguided_xml: &str) -> String {
    let d = Sha256::digest(unguided_xml.as_bytes());
    let h: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &h[0..8], &h[8..12], &h[12..16], &h[16..20], &h[20..32])
}
