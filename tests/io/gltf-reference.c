/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The tests' own glTF animation reader and evaluator, written from the spec text alone. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gltf-reference.h"

typedef struct
{
  int node;
  char *path;
  char *interp;
  guint n;          /* keys */
  guint n_comp;     /* 3 or 4 */
  double *times;    /* n */
  double *values;   /* n * n_comp, or 3 * n * n_comp for CUBICSPLINE */
} Channel;

typedef struct
{
  double t[3], q[4], s[3];
  char *name;
} Node;

typedef struct
{
  GArray *joints; /* int */
  double *ibm;    /* 16 per joint */
} Skin;

struct _RefGltf
{
  int n_nodes;
  Node *nodes;
  GPtrArray *anims; /* GArray of Channel */
  GArray *skins;    /* Skin */
};

static guint32
u32 (const guint8 *p)
{
  return (guint32) p[0] | (guint32) p[1] << 8 | (guint32) p[2] << 16 | (guint32) p[3] << 24;
}

static double
component (const guint8 *p, int type)
{
  union
  {
    guint32 u;
    float f;
  } v;

  switch (type)
    {
    case 5126:
      v.u = u32 (p);
      return v.f;
    case 5120:
      return fmax ((gint8) p[0] / 127.0, -1);
    case 5121:
      return p[0] / 255.0;
    case 5122:
      return fmax ((gint16) (p[0] | p[1] << 8) / 32767.0, -1);
    case 5123:
      return (p[0] | p[1] << 8) / 65535.0;
    default:
      return NAN;
    }
}

static int
num (const cJSON *obj, const char *key, int fallback)
{
  const cJSON *v = cJSON_GetObjectItem (obj, key);
  return cJSON_IsNumber (v) ? v->valueint : fallback;
}

/* Accessor data as doubles (no sparse: the tests' files have none). */
static double *
read_accessor (const cJSON *root, GPtrArray *buffers, int index, guint n_comp, guint *count)
{
  const cJSON *acc = cJSON_GetArrayItem (cJSON_GetObjectItem (root, "accessors"), index);
  const cJSON *view = cJSON_GetArrayItem (cJSON_GetObjectItem (root, "bufferViews"),
                                          num (acc, "bufferView", -1));
  GBytes *buf;
  const guint8 *data;
  int type = num (acc, "componentType", 0);
  int size = type == 5126 ? 4 : type == 5122 || type == 5123 ? 2 : 1;
  int stride, offset;
  double *out;

  if (acc == NULL || view == NULL || cJSON_GetObjectItem (acc, "sparse") != NULL)
    return NULL;
  buf = g_ptr_array_index (buffers, num (view, "buffer", 0));
  stride = num (view, "byteStride", size * (int) n_comp);
  offset = num (view, "byteOffset", 0) + num (acc, "byteOffset", 0);
  *count = (guint) num (acc, "count", 0);
  if ((gsize) offset + (gsize) stride * (*count - 1) + size * n_comp > g_bytes_get_size (buf))
    return NULL;
  data = (const guint8 *) g_bytes_get_data (buf, NULL) + offset;
  out = g_new (double, (gsize) *count * n_comp);
  for (guint i = 0; i < *count; i++)
    for (guint c = 0; c < n_comp; c++)
      out[i * n_comp + c] = component (data + (gsize) i * stride + c * size, type);
  return out;
}

static void
read_numbers (const cJSON *obj, const char *key, double *out, int n)
{
  const cJSON *arr = cJSON_GetObjectItem (obj, key);
  for (int i = 0; i < n && arr != NULL; i++)
    out[i] = cJSON_GetArrayItem (arr, i)->valuedouble;
}

/* Column-major TRS matrix: scale = column lengths, rotation by Shoemake's trace method. */
static void
matrix_to_trs (const double *m, Node *n)
{
  double r[3][3], trace;

  n->t[0] = m[12], n->t[1] = m[13], n->t[2] = m[14];
  for (int c = 0; c < 3; c++)
    n->s[c] = sqrt (m[4 * c] * m[4 * c] + m[4 * c + 1] * m[4 * c + 1]
                    + m[4 * c + 2] * m[4 * c + 2]);
  for (int row = 0; row < 3; row++)
    for (int c = 0; c < 3; c++)
      r[row][c] = m[4 * c + row] / n->s[c];
  trace = r[0][0] + r[1][1] + r[2][2];
  if (trace > 0)
    {
      double s = 0.5 / sqrt (trace + 1);
      n->q[3] = 0.25 / s;
      n->q[0] = (r[2][1] - r[1][2]) * s;
      n->q[1] = (r[0][2] - r[2][0]) * s;
      n->q[2] = (r[1][0] - r[0][1]) * s;
    }
  else
    {
      int i = r[1][1] > r[0][0] ? 1 : 0;
      if (r[2][2] > r[i][i])
        i = 2;
      int j = (i + 1) % 3, k = (i + 2) % 3;
      double s = sqrt (r[i][i] - r[j][j] - r[k][k] + 1);
      n->q[i] = 0.5 * s;
      s = 0.5 / s;
      n->q[3] = (r[k][j] - r[j][k]) * s;
      n->q[j] = (r[j][i] + r[i][j]) * s;
      n->q[k] = (r[k][i] + r[i][k]) * s;
    }
}

static void
channel_clear (gpointer p)
{
  Channel *c = p;
  g_free (c->path);
  g_free (c->interp);
  g_free (c->times);
  g_free (c->values);
}

RefGltf *
ref_gltf_load (const char *path, char **message)
{
  g_autofree char *contents = NULL, *dir = g_path_get_dirname (path);
  g_autoptr (GPtrArray) buffers = g_ptr_array_new_with_free_func ((GDestroyNotify) g_bytes_unref);
  gsize length;
  const char *json;
  gsize json_length;
  GBytes *glb_bin = NULL;
  cJSON *root, *item, *anim;
  RefGltf *g;
  int i;

  if (!g_file_get_contents (path, &contents, &length, NULL))
    {
      *message = g_strdup ("cannot read");
      return NULL;
    }
  json = contents;
  json_length = length;
  if (length >= 20 && memcmp (contents, "glTF", 4) == 0)
    {
      const guint8 *p = (const guint8 *) contents;
      json_length = u32 (p + 12);
      json = contents + 20;
      if (20 + json_length + 8 <= length)
        glb_bin = g_bytes_new (p + 28 + json_length, u32 (p + 20 + json_length));
    }
  root = cJSON_ParseWithLength (json, json_length);
  if (root == NULL)
    {
      *message = g_strdup ("bad JSON");
      g_clear_pointer (&glb_bin, g_bytes_unref);
      return NULL;
    }
  cJSON_ArrayForEach (item, cJSON_GetObjectItem (root, "buffers"))
  {
    const cJSON *uri = cJSON_GetObjectItem (item, "uri");
    if (uri == NULL)
      g_ptr_array_add (buffers, g_bytes_ref (glb_bin));
    else if (g_str_has_prefix (uri->valuestring, "data:"))
      {
        gsize n;
        guchar *d = g_base64_decode (strchr (uri->valuestring, ',') + 1, &n);
        g_ptr_array_add (buffers, g_bytes_new_take (d, n));
      }
    else
      {
        g_autofree char *name = g_uri_unescape_string (uri->valuestring, NULL);
        g_autofree char *file = g_build_filename (dir, name, NULL);
        char *d;
        gsize n;
        if (!g_file_get_contents (file, &d, &n, NULL))
          {
            *message = g_strdup_printf ("cannot read %s", file);
            cJSON_Delete (root);
            g_clear_pointer (&glb_bin, g_bytes_unref);
            return NULL;
          }
        g_ptr_array_add (buffers, g_bytes_new_take (d, n));
      }
  }
  g_clear_pointer (&glb_bin, g_bytes_unref);

  g = g_new0 (RefGltf, 1);
  g->n_nodes = cJSON_GetArraySize (cJSON_GetObjectItem (root, "nodes"));
  g->nodes = g_new0 (Node, MAX (g->n_nodes, 1));
  g->anims = g_ptr_array_new_with_free_func ((GDestroyNotify) g_array_unref);
  i = 0;
  cJSON_ArrayForEach (item, cJSON_GetObjectItem (root, "nodes"))
  {
    Node *n = &g->nodes[i++];
    const cJSON *name = cJSON_GetObjectItem (item, "name");
    double m[16];
    n->q[3] = 1;
    n->s[0] = n->s[1] = n->s[2] = 1;
    n->name = cJSON_IsString (name) ? g_strdup (name->valuestring) : NULL;
    read_numbers (item, "translation", n->t, 3);
    read_numbers (item, "rotation", n->q, 4);
    read_numbers (item, "scale", n->s, 3);
    if (cJSON_GetObjectItem (item, "matrix") != NULL)
      {
        read_numbers (item, "matrix", m, 16);
        matrix_to_trs (m, n);
      }
  }
  g->skins = g_array_new (FALSE, TRUE, sizeof (Skin));
  cJSON_ArrayForEach (item, cJSON_GetObjectItem (root, "skins"))
  {
    Skin skin = { g_array_new (FALSE, FALSE, sizeof (int)), NULL };
    const cJSON *joint;
    guint count = 0;
    cJSON_ArrayForEach (joint, cJSON_GetObjectItem (item, "joints"))
    {
      g_array_append_val (skin.joints, joint->valueint);
    }
    skin.ibm = read_accessor (root, buffers, num (item, "inverseBindMatrices", -1), 16, &count);
    g_array_append_val (g->skins, skin);
    if (skin.ibm == NULL || count != skin.joints->len)
      {
        *message = g_strdup ("unexpected skin");
        ref_gltf_free (g);
        cJSON_Delete (root);
        return NULL;
      }
  }
  cJSON_ArrayForEach (anim, cJSON_GetObjectItem (root, "animations"))
  {
    GArray *channels = g_array_new (FALSE, TRUE, sizeof (Channel));
    const cJSON *samplers = cJSON_GetObjectItem (anim, "samplers");
    g_array_set_clear_func (channels, channel_clear);
    g_ptr_array_add (g->anims, channels);
    cJSON_ArrayForEach (item, cJSON_GetObjectItem (anim, "channels"))
    {
      const cJSON *target = cJSON_GetObjectItem (item, "target");
      const cJSON *sampler = cJSON_GetArrayItem (samplers, num (item, "sampler", -1));
      const cJSON *interp = cJSON_GetObjectItem (sampler, "interpolation");
      Channel c = { 0 };
      guint n_out = 0;

      c.node = num (target, "node", -1);
      c.path = g_strdup (cJSON_GetObjectItem (target, "path")->valuestring);
      c.interp = g_strdup (interp != NULL ? interp->valuestring : "LINEAR");
      if (strcmp (c.path, "weights") == 0)
        {
          channel_clear (&c);
          continue;
        }
      c.n_comp = strcmp (c.path, "rotation") == 0 ? 4 : 3;
      c.times = read_accessor (root, buffers, num (sampler, "input", -1), 1, &c.n);
      c.values = read_accessor (root, buffers, num (sampler, "output", -1), c.n_comp, &n_out);
      if (c.times == NULL || c.values == NULL
          || n_out != c.n * (strcmp (c.interp, "CUBICSPLINE") == 0 ? 3 : 1))
        {
          *message = g_strdup ("unexpected accessor");
          channel_clear (&c);
          ref_gltf_free (g);
          cJSON_Delete (root);
          return NULL;
        }
      g_array_append_val (channels, c);
    }
  }
  cJSON_Delete (root);
  return g;
}

void
ref_gltf_free (RefGltf *g)
{
  for (int i = 0; i < g->n_nodes; i++)
    g_free (g->nodes[i].name);
  g_free (g->nodes);
  g_ptr_array_unref (g->anims);
  for (guint i = 0; g->skins != NULL && i < g->skins->len; i++)
    {
      g_array_unref (g_array_index (g->skins, Skin, i).joints);
      g_free (g_array_index (g->skins, Skin, i).ibm);
    }
  if (g->skins != NULL)
    g_array_unref (g->skins);
  g_free (g);
}

int
ref_gltf_n_nodes (const RefGltf *g)
{
  return g->n_nodes;
}

const char *
ref_gltf_node_name (const RefGltf *g, int node)
{
  return g->nodes[node].name;
}

int
ref_gltf_n_animations (const RefGltf *g)
{
  return (int) g->anims->len;
}

static int
cmp (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

GArray *
ref_gltf_times (const RefGltf *g, int anim)
{
  GArray *channels = g_ptr_array_index (g->anims, anim);
  GArray *times = g_array_new (FALSE, FALSE, sizeof (double));
  guint k = 0;

  for (guint c = 0; c < channels->len; c++)
    {
      Channel *ch = &g_array_index (channels, Channel, c);
      g_array_append_vals (times, ch->times, ch->n);
    }
  qsort (times->data, times->len, sizeof (double), cmp);
  for (guint i = 0; i < times->len; i++)
    if (k == 0 || g_array_index (times, double, i) != g_array_index (times, double, k - 1))
      g_array_index (times, double, k++) = g_array_index (times, double, i);
  g_array_set_size (times, k);
  return times;
}

static const Channel *
find (const RefGltf *g, int anim, int node, const char *path)
{
  GArray *channels = g_ptr_array_index (g->anims, anim);
  for (guint c = 0; c < channels->len; c++)
    {
      const Channel *ch = &g_array_index (channels, Channel, c);
      if (ch->node == node && strcmp (ch->path, path) == 0)
        return ch;
    }
  return NULL;
}

gboolean
ref_gltf_animates (const RefGltf *g, int anim, int node, const char *path)
{
  return find (g, anim, node, path) != NULL;
}

const char *
ref_gltf_interpolation (const RefGltf *g, int anim, int node, const char *path)
{
  const Channel *c = find (g, anim, node, path);
  return c != NULL ? c->interp : NULL;
}

guint
ref_gltf_n_keys (const RefGltf *g, int anim, int node, const char *path)
{
  const Channel *c = find (g, anim, node, path);
  return c != NULL ? c->n : 0;
}

static void
normalize4 (double *q)
{
  double len = sqrt (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int k = 0; k < 4; k++)
    q[k] /= len;
}

/* The spec's slerp: the shorter arc (negate one end when the dot is negative). */
static void
spec_slerp (const double *a, const double *b_in, double u, double *out)
{
  double b[4], d = a[0] * b_in[0] + a[1] * b_in[1] + a[2] * b_in[2] + a[3] * b_in[3];
  double s = d < 0 ? -1 : 1, wa, wb;

  d = fabs (d);
  for (int k = 0; k < 4; k++)
    b[k] = s * b_in[k];
  if (d > 1 - 1e-12)
    wa = 1 - u, wb = u;
  else
    {
      double angle = acos (d);
      wa = sin ((1 - u) * angle) / sin (angle);
      wb = sin (u * angle) / sin (angle);
    }
  for (int k = 0; k < 4; k++)
    out[k] = wa * a[k] + wb * b[k];
  normalize4 (out);
}

static void
evaluate_channel (const Channel *c, double time, double *out)
{
  gboolean cubic = strcmp (c->interp, "CUBICSPLINE") == 0;
  guint stride = (cubic ? 3 : 1) * c->n_comp, off = cubic ? c->n_comp : 0;
  guint i = 0;
  double u, dt;
  const double *v0, *v1;

  if (time <= c->times[0] || c->n == 1)
    {
      memcpy (out, c->values + off, c->n_comp * sizeof (double));
    }
  else if (time >= c->times[c->n - 1])
    memcpy (out, c->values + (c->n - 1) * stride + off, c->n_comp * sizeof (double));
  else
    {
      while (c->times[i + 1] <= time)
        i++;
      dt = c->times[i + 1] - c->times[i];
      u = (time - c->times[i]) / dt;
      v0 = c->values + i * stride + off;
      v1 = c->values + (i + 1) * stride + off;
      if (strcmp (c->interp, "STEP") == 0)
        memcpy (out, v0, c->n_comp * sizeof (double));
      else if (cubic)
        {
          const double *b0 = v0 + c->n_comp, *a1 = v1 - c->n_comp;
          double u2 = u * u, u3 = u2 * u;
          for (guint k = 0; k < c->n_comp; k++)
            out[k] = (2 * u3 - 3 * u2 + 1) * v0[k] + dt * (u3 - 2 * u2 + u) * b0[k]
                     + (-2 * u3 + 3 * u2) * v1[k] + dt * (u3 - u2) * a1[k];
        }
      else if (c->n_comp == 4)
        {
          double a[4], b[4];
          memcpy (a, v0, sizeof a);
          memcpy (b, v1, sizeof b);
          normalize4 (a);
          normalize4 (b);
          spec_slerp (a, b, u, out);
        }
      else
        for (guint k = 0; k < 3; k++)
          out[k] = v0[k] + u * (v1[k] - v0[k]);
    }
  if (c->n_comp == 4)
    normalize4 (out);
}

void
ref_gltf_evaluate (const RefGltf *g, int anim, int node, double time, double *t, double *q,
                   double *s)
{
  const Node *n = &g->nodes[node];
  const Channel *c;

  memcpy (t, n->t, sizeof n->t);
  memcpy (q, n->q, sizeof n->q);
  memcpy (s, n->s, sizeof n->s);
  if ((c = find (g, anim, node, "translation")) != NULL)
    evaluate_channel (c, time, t);
  if ((c = find (g, anim, node, "rotation")) != NULL)
    evaluate_channel (c, time, q);
  if ((c = find (g, anim, node, "scale")) != NULL)
    evaluate_channel (c, time, s);
}

int
ref_gltf_n_skins (const RefGltf *g)
{
  return (int) g->skins->len;
}

GArray *
ref_gltf_skin_joints (const RefGltf *g, int skin)
{
  return g_array_index (g->skins, Skin, skin).joints;
}

const double *
ref_gltf_skin_ibm (const RefGltf *g, int skin)
{
  return g_array_index (g->skins, Skin, skin).ibm;
}
