#!/usr/bin/python3
"""Reading the rfid_sensor_model YAML model files from Python (plots). The C++ loaders are the reference:
these readers check only format and version, and reshape the arrays."""
import numpy as np
import yaml

try:
    _Loader = yaml.CSafeLoader
except AttributeError:  # PyYAML without libyaml
    _Loader = yaml.SafeLoader


def _load(path, expected_format):
    with open(path) as f:
        doc = yaml.load(f, Loader=_Loader)
    if not isinstance(doc, dict) or doc.get('format') != expected_format:
        raise SystemExit(f"{path}: not a {expected_format} file")
    if doc.get('version') != 1:
        raise SystemExit(f"{path}: unsupported version {doc.get('version')}")
    return doc


def load_antenna_model(path):
    """dict with grid (min_corner, cell_size, cells), arrays shaped [nz, ny, nx]."""
    doc = _load(path, 'rfid_sensor_model/antenna_model')
    nx, ny, nz = doc['grid']['cells']
    model = {'doc': doc, 'dims': doc['dims'], 'type': doc['type'],
             'min_corner': np.array(doc['grid']['min_corner'], float),
             'cell_size': np.array(doc['grid']['cell_size'], float), 'cells': (nx, ny, nz),
             'floor': doc.get('floor_probability', 1e-3), 'info': doc.get('info', {})}
    for key in ('p_detect', 'rss_mean', 'rss_std', 'detections', 'observations'):
        if key in doc:
            model[key] = np.array(doc[key], float).reshape(nz, ny, nx)
    return model


def load_fingerprint_model(path):
    doc = _load(path, 'rfid_sensor_model/fingerprint_model')
    table = np.array(doc['table'], float)
    d = np.arange(doc['distance_bins']) * doc['distance_step']
    return {'doc': doc, 'k_max': doc['k_max'], 'distance': d, 'table': table,
            'prior': np.array(doc['prior'], float) if 'prior' in doc else None, 'info': doc.get('info', {})}
