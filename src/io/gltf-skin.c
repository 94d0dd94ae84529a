/* SPDX-License-Identifier: GPL-3.0-or-later */
/* glTF 2.0 export of a skin and a bone mesh (octahedral bone shapes, rigidly skinned), so that
 * viewers that only draw meshes show the skeleton moving. */
#include "config.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "gltf-private.h"
#include "sample.h"

/* Inverse of an affine matrix (rotation * scale, translation; last row 0 0 0 1). */
static BMat4
affine_inverse (BMat4 m)
{
  BMat4 r = b_mat4_identity ();
  double (*a)[4] = m.m;
  double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
               - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
               + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);

  r.m[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) / det;
  r.m[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det;
  r.m[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det;
  r.m[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) / det;
  r.m[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det;
  r.m[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det;
  r.m[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) / det;
  r.m[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det;
  r.m[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det;
  for (int i = 0; i < 3; i++)
    r.m[i][3] = -(r.m[i][0] * a[0][3] + r.m[i][1] * a[1][3] + r.m[i][2] * a[2][3]);
  return r;
}

typedef struct
{
  GArray *positions; /* double, 3 per vertex */
  GArray *joints;    /* guint32, 4 per vertex */
  GArray *weights;   /* double, 4 per vertex */
  GArray *indices;   /* guint32 */
} Mesh;

static void
add_vertex (Mesh *mesh, BVec3 p, guint joint)
{
  double pos[3] = { p.x, p.y, p.z }, w[4] = { 1, 0, 0, 0 };
  guint32 j[4] = { joint, 0, 0, 0 };

  g_array_append_vals (mesh->positions, pos, 3);
  g_array_append_vals (mesh->joints, j, 4);
  g_array_append_vals (mesh->weights, w, 4);
}

/* An octahedron from head to tail whose waist (a tenth of the way) is a tenth of its length
 * wide, the shape Blender draws bones with. Faces wind counter-clockwise seen from outside. */
static void
add_octahedron (Mesh *mesh, BVec3 head, BVec3 tail, guint joint)
{
  BVec3 d = b_vec3_sub (tail, head);
  double len = b_vec3_length (d);
  BVec3 u = b_vec3_scale (d, 1 / len);
  BVec3 axis = fabs (u.x) < 0.6 ? b_vec3 (1, 0, 0) : b_vec3 (0, 1, 0);
  BVec3 e1 = b_vec3_normalize (b_vec3_cross (u, axis)), e2 = b_vec3_cross (u, e1);
  BVec3 waist = b_vec3_add (head, b_vec3_scale (d, 0.1));
  guint base = mesh->positions->len / 3;

  add_vertex (mesh, head, joint);
  add_vertex (mesh, tail, joint);
  for (int k = 0; k < 4; k++)
    {
      double angle = k * G_PI / 2;
      BVec3 r = b_vec3_add (b_vec3_scale (e1, cos (angle)), b_vec3_scale (e2, sin (angle)));
      add_vertex (mesh, b_vec3_add (waist, b_vec3_scale (r, 0.1 * len)), joint);
    }
  for (guint k = 0; k < 4; k++)
    {
      guint32 r0 = base + 2 + k, r1 = base + 2 + (k + 1) % 4;
      guint32 tri[6] = { base, r1, r0, base + 1, r0, r1 };
      g_array_append_vals (mesh->indices, tri, 6);
    }
}

static gboolean
write_tree (BGltfWriter *w, const BSkeleton *skeleton, const BMat4 *world, guint root,
            double min_len, cJSON *nodes, cJSON *scene_nodes, GError **error)
{
  guint n_bones = b_skeleton_n_bones (skeleton);
  g_autofree int *joint_of = g_new (int, n_bones);
  g_autoptr (GArray) joints = g_array_new (FALSE, FALSE, sizeof (guint));
  g_autoptr (GArray) ibm = g_array_new (FALSE, FALSE, sizeof (double));
  Mesh mesh = {
    g_array_new (FALSE, FALSE, sizeof (double)),
    g_array_new (FALSE, FALSE, sizeof (guint32)),
    g_array_new (FALSE, FALSE, sizeof (double)),
    g_array_new (FALSE, FALSE, sizeof (guint32)),
  };
  const char *root_name = b_skeleton_bone (skeleton, root)->name;
  g_autofree char *what = g_strdup_printf (_("skin of “%s”"), root_name);
  g_autofree char *mesh_name = g_strdup_printf ("%s bones", root_name);
  cJSON *json_joints, *skin, *attributes, *prim, *mesh_json, *node;
  int a_ibm, a_pos, a_joints, a_weights, a_indices;
  gboolean ok = FALSE;

  w->what = what;
  for (guint i = 0; i < n_bones; i++)
    {
      joint_of[i] = -1;
      if (i == root || b_skeleton_is_ancestor (skeleton, root, i))
        {
          BMat4 inv = affine_inverse (world[i]);
          joint_of[i] = (int) joints->len;
          g_array_append_val (joints, i);
          /* glTF matrices are column-major. */
          for (int c = 0; c < 4; c++)
            for (int r = 0; r < 4; r++)
              g_array_append_val (ibm, inv.m[r][c]);
        }
    }
  for (guint k = 0; k < joints->len; k++)
    {
      guint i = g_array_index (joints, guint, k);
      int parent = b_skeleton_bone (skeleton, i)->parent;
      BVec3 head, tail;

      if (parent < 0)
        continue;
      head = b_mat4_get_translation (world[parent]);
      tail = b_mat4_get_translation (world[i]);
      if (b_vec3_length (b_vec3_sub (tail, head)) > min_len * 1e-3)
        add_octahedron (&mesh, head, tail, (guint) joint_of[parent]);
    }
  if (mesh.indices->len == 0)
    {
      /* A lone joint: a small upright diamond on it, so there is something to see. */
      BVec3 p = b_mat4_get_translation (world[root]);
      add_octahedron (&mesh, b_vec3_sub (p, b_vec3 (0, min_len / 2, 0)),
                      b_vec3_add (p, b_vec3 (0, min_len / 2, 0)), 0);
    }

  a_ibm = b_gltf_writer_add_floats (w, (double *) ibm->data, joints->len, 16, 0, error);
  if (a_ibm < 0)
    goto out;
  a_pos = b_gltf_writer_add_floats (w, (double *) mesh.positions->data, mesh.positions->len / 3,
                                    3, B_GLTF_ARRAY_BUFFER, error);
  if (a_pos < 0)
    goto out;
  a_joints = b_gltf_writer_add_uints (w, (guint32 *) mesh.joints->data, mesh.joints->len / 4, 4,
                                      joints->len <= 256 ? B_GLTF_UNSIGNED_BYTE
                                                         : B_GLTF_UNSIGNED_SHORT,
                                      B_GLTF_ARRAY_BUFFER, FALSE);
  a_weights = b_gltf_writer_add_floats (w, (double *) mesh.weights->data, mesh.weights->len / 4,
                                        4, B_GLTF_ARRAY_BUFFER, error);
  if (a_weights < 0)
    goto out;
  a_indices = b_gltf_writer_add_uints (w, (guint32 *) mesh.indices->data, mesh.indices->len, 1,
                                       mesh.positions->len / 3 <= 65535 ? B_GLTF_UNSIGNED_SHORT
                                                                        : B_GLTF_UNSIGNED_INT,
                                       B_GLTF_ELEMENT_ARRAY_BUFFER, FALSE);

  skin = cJSON_CreateObject ();
  cJSON_AddItemToArray (cJSON_GetObjectItem (w->root, "skins"), skin);
  cJSON_AddStringToObject (skin, "name", root_name);
  cJSON_AddNumberToObject (skin, "inverseBindMatrices", a_ibm);
  cJSON_AddNumberToObject (skin, "skeleton", root);
  json_joints = cJSON_AddArrayToObject (skin, "joints");
  for (guint k = 0; k < joints->len; k++)
    cJSON_AddItemToArray (json_joints, cJSON_CreateNumber (g_array_index (joints, guint, k)));

  mesh_json = cJSON_CreateObject ();
  cJSON_AddItemToArray (cJSON_GetObjectItem (w->root, "meshes"), mesh_json);
  cJSON_AddStringToObject (mesh_json, "name", mesh_name);
  prim = cJSON_CreateObject ();
  cJSON_AddItemToArray (cJSON_AddArrayToObject (mesh_json, "primitives"), prim);
  attributes = cJSON_AddObjectToObject (prim, "attributes");
  cJSON_AddNumberToObject (attributes, "POSITION", a_pos);
  cJSON_AddNumberToObject (attributes, "JOINTS_0", a_joints);
  cJSON_AddNumberToObject (attributes, "WEIGHTS_0", a_weights);
  cJSON_AddNumberToObject (prim, "indices", a_indices);

  /* The skinned node sits at the scene root without a transform: glTF ignores a skinned
   * node's own transform, and the validator warns about one that has any. */
  node = cJSON_CreateObject ();
  cJSON_AddStringToObject (node, "name", mesh_name);
  cJSON_AddNumberToObject (node, "mesh", cJSON_GetArraySize (cJSON_GetObjectItem (w->root,
                                                                                 "meshes"))
                                           - 1);
  cJSON_AddNumberToObject (node, "skin",
                           cJSON_GetArraySize (cJSON_GetObjectItem (w->root, "skins")) - 1);
  cJSON_AddItemToArray (nodes, node);
  cJSON_AddItemToArray (scene_nodes, cJSON_CreateNumber (cJSON_GetArraySize (nodes) - 1));
  ok = TRUE;

out:
  g_array_unref (mesh.positions);
  g_array_unref (mesh.joints);
  g_array_unref (mesh.weights);
  g_array_unref (mesh.indices);
  w->what = NULL;
  return ok;
}

gboolean
b_gltf_export_skin (BGltfWriter *w, const BDocument *doc, double scale, cJSON *nodes,
                    cJSON *scene_nodes, GError **error)
{
  const BSkeleton *skeleton = doc->skeleton;
  guint n_bones = b_skeleton_n_bones (skeleton);
  g_autofree BMat4 *world = g_new (BMat4, n_bones);
  double longest = 0;

  b_gltf_rest_world (skeleton, scale, world);
  for (guint i = 0; i < n_bones; i++)
    {
      int parent = b_skeleton_bone (skeleton, i)->parent;
      if (parent >= 0)
        longest = MAX (longest, b_vec3_length (b_vec3_sub (b_mat4_get_translation (world[i]),
                                                           b_mat4_get_translation (
                                                             world[parent]))));
    }
  if (!(longest > 0) || !isfinite (longest))
    longest = fabs (scale);
  cJSON_AddArrayToObject (w->root, "skins");
  cJSON_AddArrayToObject (w->root, "meshes");
  /* A skin's joints must have one common root, so each root gets its own skin and mesh. */
  for (guint i = 0; i < n_bones; i++)
    if (b_skeleton_bone (skeleton, i)->parent < 0
        && !write_tree (w, skeleton, world, i, longest * 0.1, nodes, scene_nodes, error))
      return FALSE;
  return TRUE;
}
