/* Protobuf wire-format walks for the WOMD decoder: the bulk of a Scenario (track states, map points, lane
 * links, signal reports) read straight from a record's bytes into arrays.
 *
 * Schema-free: the caller (converters/womd/native_readers.py) passes field numbers and value kinds taken from
 * the generated descriptors. Every function returns None where it meets something it does not read as the
 * protobuf parser would (a malformed or truncated field, a group, a listed field with another wire type, a
 * closed-enum value outside its range); the caller then reads that part another way. Fields not listed are
 * skipped, as the field-by-field readers ignore them; a scalar seen twice keeps its last value, and entries of
 * one singular message written to the same row merge, as the parser merges them.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>
#include <string.h>

typedef struct {
    const uint8_t *p;
    const uint8_t *end;
} Cursor;

/* A varint at c->p; 0 on a truncated or over-long one. */
static inline int read_varint(Cursor *c, uint64_t *value) {
    if (c->p < c->end && !(*c->p & 0x80)) {  /* most keys, lengths and small values: one byte */
        *value = *c->p++;
        return 1;
    }
    uint64_t v = 0;
    for (int shift = 0; shift < 70; shift += 7) {
        if (c->p >= c->end) return 0;
        uint8_t byte = *c->p++;
        v |= (uint64_t)(byte & 0x7F) << shift;
        if (!(byte & 0x80)) {
            *value = v;
            return 1;
        }
    }
    return 0;
}

/* The field at c->p: its number, wire type, and for a length-delimited one its payload [*start, *stop). For
 * the other wire types *start points at the value. Advances past the field; 0 if it is malformed or a group. */
static inline int next_field(Cursor *c, uint32_t *number, int *wire_type, const uint8_t **start, const uint8_t **stop) {
    uint64_t tag, size;
    if (!read_varint(c, &tag) || tag >> 32 || (tag >> 3) == 0) return 0;
    *number = (uint32_t)(tag >> 3);
    *wire_type = (int)(tag & 7);
    *start = c->p;
    switch (*wire_type) {
    case 0:
        if (!read_varint(c, &size)) return 0;
        break;
    case 1:
        if (c->end - c->p < 8) return 0;
        c->p += 8;
        break;
    case 2:
        if (!read_varint(c, &size) || size > (uint64_t)(c->end - c->p)) return 0;
        *start = c->p;
        c->p += size;
        break;
    case 5:
        if (c->end - c->p < 4) return 0;
        c->p += 4;
        break;
    default:
        return 0;
    }
    *stop = c->p;
    return 1;
}

/* The int64 buffer ``obj`` of n items (n = -1: any). */
static int int64_view(PyObject *obj, Py_buffer *view, Py_ssize_t n) {
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) return 0;
    if (view->itemsize != 8 || (view->format && strcmp(view->format, "q") && strcmp(view->format, "l")
                                && strcmp(view->format, "<q") && strcmp(view->format, "<l"))
        || (n >= 0 && view->len / 8 != n)) {
        PyBuffer_Release(view);
        PyErr_SetString(PyExc_TypeError, "expected an int64 array of the right length");
        return 0;
    }
    return 1;
}

/* The field-number table of a tuple of field numbers (1..63): each number's place in it, -1 for the others. */
static int field_table(PyObject *fields_obj, int8_t index_of[64]) {
    memset(index_of, -1, 64);
    if (PyTuple_GET_SIZE(fields_obj) > 64) {
        PyErr_SetString(PyExc_ValueError, "at most 64 fields");
        return 0;
    }
    for (Py_ssize_t k = 0; k < PyTuple_GET_SIZE(fields_obj); k++) {
        unsigned long number = PyLong_AsUnsignedLong(PyTuple_GET_ITEM(fields_obj, k));
        if (PyErr_Occurred()) return 0;
        if (number == 0 || number >= 64) {
            PyErr_SetString(PyExc_ValueError, "field numbers 1..63 only");
            return 0;
        }
        index_of[number] = (int8_t)k;
    }
    return 1;
}

/* The data buffer and the int64 start and end arrays of the messages, checked; 0 with an exception set. */
static int message_views(PyObject *args_data, PyObject *starts_obj, PyObject *ends_obj, Py_buffer *data,
                         Py_buffer *starts, Py_buffer *ends) {
    if (PyObject_GetBuffer(args_data, data, PyBUF_C_CONTIGUOUS) < 0) return 0;
    if (!int64_view(starts_obj, starts, -1)) {
        PyBuffer_Release(data);
        return 0;
    }
    if (!int64_view(ends_obj, ends, starts->len / 8)) {
        PyBuffer_Release(starts);
        PyBuffer_Release(data);
        return 0;
    }
    return 1;
}

static void release_views(Py_buffer *data, Py_buffer *starts, Py_buffer *ends) {
    PyBuffer_Release(ends);
    PyBuffer_Release(starts);
    PyBuffer_Release(data);
}

/* Calls each(i, k, payload start, payload end, ctx) for every length-delimited entry of a listed field (k: its
 * place in the list) of each message i; counts them. -1 where a message is malformed or a listed field has
 * another wire type, or where ``each`` returns 0. */
typedef int (*EntryFn)(Py_ssize_t i, int k, Py_ssize_t a, Py_ssize_t b, void *ctx);

static Py_ssize_t walk_entries(const Py_buffer *data, const Py_buffer *starts, const Py_buffer *ends,
                               const int8_t index_of[64], EntryFn each, void *ctx) {
    const uint8_t *base = data->buf;
    const int64_t *s = starts->buf, *e = ends->buf;
    Py_ssize_t found = 0;
    for (Py_ssize_t i = 0; i < starts->len / 8; i++) {
        if (s[i] < 0 || e[i] < s[i] || e[i] > data->len) return -1;
        Cursor c = {base + s[i], base + e[i]};
        while (c.p < c.end) {
            uint32_t number;
            int wire_type;
            const uint8_t *a, *b;
            if (!next_field(&c, &number, &wire_type, &a, &b)) return -1;
            int k = number < 64 ? index_of[number] : -1;
            if (k < 0) continue;
            if (wire_type != 2) return -1;
            if (each && !each(i, k, a - base, b - base, ctx)) return -1;
            found++;
        }
    }
    return found;
}

typedef struct {
    int64_t *starts, *ends, *parents, *which;
    Py_ssize_t n;
} SpanOut;

static int put_span(Py_ssize_t i, int k, Py_ssize_t a, Py_ssize_t b, void *ctx) {
    SpanOut *out = ctx;
    out->starts[out->n] = a;
    out->ends[out->n] = b;
    out->parents[out->n] = i;
    out->which[out->n++] = k;
    return 1;
}

/* spans(data, starts, ends, fields) -> (starts, ends, parents, which) as int64 bytes, or None.
 *
 * For each message data[starts[i]:ends[i]], the payload span of every length-delimited entry of one of the
 * field numbers ``fields`` (a tuple), in record order: its parent message i and the index of its field in
 * ``fields``. */
static PyObject *spans(PyObject *self, PyObject *args) {
    PyObject *data_obj, *starts_obj, *ends_obj, *fields_obj, *result = NULL;
    Py_buffer data, starts, ends;
    int8_t index_of[64];
    if (!PyArg_ParseTuple(args, "OOOO!", &data_obj, &starts_obj, &ends_obj, &PyTuple_Type, &fields_obj)
        || !field_table(fields_obj, index_of) || !message_views(data_obj, starts_obj, ends_obj, &data, &starts, &ends))
        return NULL;
    Py_ssize_t n = walk_entries(&data, &starts, &ends, index_of, NULL, NULL);
    if (n < 0) {
        release_views(&data, &starts, &ends);
        Py_RETURN_NONE;
    }
    PyObject *parts[4] = {NULL};
    for (int j = 0; j < 4; j++) {
        parts[j] = PyBytes_FromStringAndSize(NULL, n * 8);
        if (!parts[j]) goto done;
    }
    SpanOut out = {(int64_t *)PyBytes_AS_STRING(parts[0]), (int64_t *)PyBytes_AS_STRING(parts[1]),
                   (int64_t *)PyBytes_AS_STRING(parts[2]), (int64_t *)PyBytes_AS_STRING(parts[3]), 0};
    walk_entries(&data, &starts, &ends, index_of, put_span, &out);
    result = PyTuple_Pack(4, parts[0], parts[1], parts[2], parts[3]);
done:
    for (int j = 0; j < 4; j++) Py_XDECREF(parts[j]);
    release_views(&data, &starts, &ends);
    return result;
}

static int count_entry(Py_ssize_t i, int k, Py_ssize_t a, Py_ssize_t b, void *ctx) {
    (void)k, (void)a, (void)b;
    ((int64_t *)ctx)[i]++;
    return 1;
}

/* counts(data, starts, ends, field) -> int64 bytes, or None: how many entries of the length-delimited field
 * ``field`` each message data[starts[i]:ends[i]] holds. */
static PyObject *counts(PyObject *self, PyObject *args) {
    PyObject *data_obj, *starts_obj, *ends_obj;
    Py_buffer data, starts, ends;
    unsigned int field;
    if (!PyArg_ParseTuple(args, "OOOI", &data_obj, &starts_obj, &ends_obj, &field)) return NULL;
    if (field == 0 || field >= 64) return PyErr_Format(PyExc_ValueError, "field numbers 1..63 only, got %u", field);
    int8_t index_of[64];
    memset(index_of, -1, sizeof index_of);
    index_of[field] = 0;
    if (!message_views(data_obj, starts_obj, ends_obj, &data, &starts, &ends)) return NULL;
    PyObject *out = PyBytes_FromStringAndSize(NULL, starts.len);
    if (out) {
        memset(PyBytes_AS_STRING(out), 0, starts.len);
        if (walk_entries(&data, &starts, &ends, index_of, count_entry, PyBytes_AS_STRING(out)) < 0) {
            Py_DECREF(out);
            out = Py_NewRef(Py_None);
        }
    }
    release_views(&data, &starts, &ends);
    return out;
}

/* Value kinds: how a field's value is read and stored. */
enum { DOUBLE = 'd', FLOAT = 'f', BOOL = '?', INT64 = 'q', INT32 = 'i', ENUM = 'e' };

typedef struct {
    uint32_t number;
    int kind;
    int64_t max_enum;  /* ENUM: the largest known value (the known values are 0..max_enum) */
    char *out;         /* the column, stride bytes per row */
    Py_ssize_t offset, stride, rows;
} Column;

/* Reads the listed scalar fields of the message [p, end) into row ``row`` of their columns; 0 where a listed
 * field has another wire type, the row is past a column's end, an enum value is unknown, or the message is
 * malformed. */
static int read_message(Column *const by_number[64], const uint8_t *p, const uint8_t *end, int64_t row) {
    Cursor c = {p, end};
    while (c.p < c.end) {
        uint32_t number;
        int wire_type;
        const uint8_t *a, *b;
        if (!next_field(&c, &number, &wire_type, &a, &b)) return 0;
        Column *col = number < 64 ? by_number[number] : NULL;
        if (!col) continue;
        int expected = col->kind == DOUBLE ? 1 : col->kind == FLOAT ? 5 : 0;
        Py_ssize_t item = row * col->stride + col->offset;
        if (wire_type != expected || item >= col->rows) return 0;
        uint64_t v = 0;
        if (expected == 0) {
            Cursor value = {a, b};
            read_varint(&value, &v);
        }
        switch (col->kind) {
        case DOUBLE:
            memcpy(col->out + item * 8, a, 8);
            break;
        case FLOAT:
            memcpy(col->out + item * 4, a, 4);
            break;
        case BOOL:
            col->out[item] = v != 0;
            break;
        case INT64: {
            int64_t x = (int64_t)v;
            memcpy(col->out + item * 8, &x, 8);
            break;
        }
        case INT32: {
            int32_t x = (int32_t)(uint32_t)v;
            memcpy(col->out + item * 4, &x, 4);
            break;
        }
        default: { /* ENUM */
            int32_t x = (int32_t)(uint32_t)v;
            if (x < 0 || x > col->max_enum) return 0;
            memcpy(col->out + item * 4, &x, 4);
        }
        }
    }
    return 1;
}

typedef struct {
    Column *const *by_number;
    const uint8_t *base;
    int64_t *held; /* entries read per message */
    int64_t row;   /* the next row */
} NestedRead;

static int read_entry(Py_ssize_t i, int k, Py_ssize_t a, Py_ssize_t b, void *ctx) {
    NestedRead *read = ctx;
    const uint8_t *base = read->base;
    (void)k;
    read->held[i]++;
    return read_message(read->by_number, base + a, base + b, read->row++);
}

/* fields(data, starts, ends, rows, spec, outs, nested=0) -> True (nested: int64 bytes), or None.
 *
 * Reads the scalar fields of each message data[starts[i]:ends[i]] into row rows[i] (rows None: row i). With
 * ``nested`` a field number, the messages read are the entries of that length-delimited field in each of those
 * messages instead, in consecutive rows from 0 (rows must be None); returned: how many each one holds.
 * ``spec``: a tuple of (field number below 64, kind, max enum value, out index, offset, stride), one per field:
 * the value goes to outs[out index] at item row * stride + offset, as a float64 ('d'), float32 ('f'), bool
 * ('?'), int64 ('q'), int32 ('i', the varint cut to 32 bits) or int32 closed enum ('e': None where negative or
 * above the max value). ``outs``: writable, zero-filled buffers of the kinds' item sizes. */
static PyObject *fields(PyObject *self, PyObject *args) {
    Py_buffer data, starts, ends, rows = {0}, outs[16];
    PyObject *data_obj, *starts_obj, *ends_obj, *rows_obj, *spec_obj, *outs_obj, *result = NULL, *found = NULL;
    Column columns[16];
    Column *by_number[64] = {0};
    Py_ssize_t nouts = 0;
    unsigned int nested = 0;
    if (!PyArg_ParseTuple(args, "OOOOO!O!|I", &data_obj, &starts_obj, &ends_obj, &rows_obj, &PyTuple_Type,
                          &spec_obj, &PyTuple_Type, &outs_obj, &nested)
        || !message_views(data_obj, starts_obj, ends_obj, &data, &starts, &ends))
        return NULL;
    Py_ssize_t n = starts.len / 8;
    if (rows_obj != Py_None && (nested || !int64_view(rows_obj, &rows, n))) {
        if (nested) PyErr_SetString(PyExc_ValueError, "rows must be None with nested");
        goto release;
    }
    if (PyTuple_GET_SIZE(outs_obj) > 16 || PyTuple_GET_SIZE(spec_obj) > 16 || nested >= 64) {
        PyErr_SetString(PyExc_ValueError, "at most 16 fields and outputs, nested field below 64");
        goto release;
    }
    for (; nouts < PyTuple_GET_SIZE(outs_obj); nouts++) {
        if (PyObject_GetBuffer(PyTuple_GET_ITEM(outs_obj, nouts), &outs[nouts], PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS) < 0)
            goto release;
    }
    for (Py_ssize_t k = 0; k < PyTuple_GET_SIZE(spec_obj); k++) {
        Column *col = &columns[k];
        int kind;
        Py_ssize_t out;
        long long max_enum;
        if (!PyArg_ParseTuple(PyTuple_GET_ITEM(spec_obj, k), "ICLnnn", &col->number, &kind, &max_enum, &out,
                              &col->offset, &col->stride))
            goto release;
        Py_ssize_t size = kind == DOUBLE || kind == INT64 ? 8 : kind == BOOL ? 1 : 4;
        if (out < 0 || out >= nouts || !strchr("df?qie", kind) || col->offset < 0 || col->stride < 1
            || col->number == 0 || col->number >= 64 || by_number[col->number]) {
            PyErr_SetString(PyExc_ValueError, "bad field spec");
            goto release;
        }
        col->kind = kind;
        col->max_enum = max_enum;
        col->out = outs[out].buf;
        col->rows = outs[out].len / size;
        by_number[col->number] = col;
    }
    const uint8_t *base = data.buf;
    const int64_t *s = starts.buf, *e = ends.buf, *r = rows.buf;
    int ok = 1;
    if (nested) {
        found = PyBytes_FromStringAndSize(NULL, n * 8);
        if (!found) goto release;
        NestedRead read = {by_number, base, (int64_t *)PyBytes_AS_STRING(found), 0};
        memset(read.held, 0, n * 8);
        int8_t index_of[64];
        memset(index_of, -1, sizeof index_of);
        index_of[nested] = 0;
        ok = walk_entries(&data, &starts, &ends, index_of, read_entry, &read) >= 0;
    } else {
        for (Py_ssize_t i = 0; ok && i < n; i++) {
            int64_t row = r ? r[i] : i;
            ok = s[i] >= 0 && e[i] >= s[i] && e[i] <= data.len && row >= 0
                 && read_message(by_number, base + s[i], base + e[i], row);
        }
    }
    result = !ok ? Py_NewRef(Py_None) : nested ? Py_NewRef(found) : Py_NewRef(Py_True);
release:
    Py_XDECREF(found);
    for (Py_ssize_t k = 0; k < nouts; k++) PyBuffer_Release(&outs[k]);
    if (rows.buf) PyBuffer_Release(&rows);
    release_views(&data, &starts, &ends);
    return result;
}

/* varints(data, starts, ends, field) -> (values, parents) as int64 bytes, or None.
 *
 * Every value of the repeated int64 field ``field`` of each message data[starts[i]:ends[i]], packed or not,
 * in record order, with its parent message i. */
static PyObject *varints(PyObject *self, PyObject *args) {
    PyObject *data_obj, *starts_obj, *ends_obj, *result = NULL;
    Py_buffer data, starts, ends;
    unsigned int field;
    if (!PyArg_ParseTuple(args, "OOOI", &data_obj, &starts_obj, &ends_obj, &field)
        || !message_views(data_obj, starts_obj, ends_obj, &data, &starts, &ends))
        return NULL;
    const uint8_t *base = data.buf;
    const int64_t *s = starts.buf, *e = ends.buf;
    PyObject *values = NULL, *parents = NULL;
    /* Two walks: the first counts the values (and checks), the second writes them. */
    for (int pass = 0; pass < 2; pass++) {
        Py_ssize_t count = 0;
        int64_t *v_out = values ? (int64_t *)PyBytes_AS_STRING(values) : NULL;
        int64_t *p_out = parents ? (int64_t *)PyBytes_AS_STRING(parents) : NULL;
        for (Py_ssize_t i = 0; i < starts.len / 8; i++) {
            if (s[i] < 0 || e[i] < s[i] || e[i] > data.len) goto refuse;
            Cursor c = {base + s[i], base + e[i]};
            while (c.p < c.end) {
                uint32_t number;
                int wire_type;
                const uint8_t *a, *b;
                if (!next_field(&c, &number, &wire_type, &a, &b)) goto refuse;
                if (number != field) continue;
                if (wire_type != 0 && wire_type != 2) goto refuse;
                Cursor packed = {a, b};
                do {
                    uint64_t v;
                    if (!read_varint(&packed, &v)) goto refuse;
                    if (v_out) {
                        v_out[count] = (int64_t)v;
                        p_out[count] = i;
                    }
                    count++;
                } while (packed.p < packed.end);
            }
        }
        if (pass == 0) {
            values = PyBytes_FromStringAndSize(NULL, count * 8);
            parents = PyBytes_FromStringAndSize(NULL, count * 8);
            if (!values || !parents) goto done;
        }
    }
    result = PyTuple_Pack(2, values, parents);
    goto done;
refuse:
    result = Py_NewRef(Py_None);
done:
    Py_XDECREF(values);
    Py_XDECREF(parents);
    release_views(&data, &starts, &ends);
    return result;
}

static PyMethodDef methods[] = {
    {"spans", spans, METH_VARARGS, "spans(data, starts, ends, fields) -> (starts, ends, parents, which) or None"},
    {"fields", fields, METH_VARARGS, "fields(data, starts, ends, rows, spec, outs, nested=0) -> True / bytes or None"},
    {"counts", counts, METH_VARARGS, "counts(data, starts, ends, field) -> int64 bytes or None"},
    {"varints", varints, METH_VARARGS, "varints(data, starts, ends, field) -> (values, parents) or None"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_wire", "Protobuf wire-format walks (see _wire.c).", -1,
                                    methods};

/* API: the version of these functions' contract, which native_readers.py checks (a stale build is not used). */
PyMODINIT_FUNC PyInit__wire(void) {
    PyObject *m = PyModule_Create(&module);
    if (m && PyModule_AddIntConstant(m, "API", 1) < 0) Py_CLEAR(m);
    return m;
}
